# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Data the tests use: the raw scan in ../shared/data and the ground-truth meshes
# unpacked by .ci/run (Debian's libcgal-demo) into DELAUNAYMLS_TEST_DATA.
set(DELAUNAYMLS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder holding bun000.ply (the raw range scan)")
set(DELAUNAYMLS_TEST_DATA "${PROJECT_SOURCE_DIR}/build/testdata" CACHE PATH
  "Folder holding the ground-truth meshes (triceratops.off, bunny00.off, ...)")

add_subdirectory(Cxx)
add_subdirectory(Reliability)

# A VTK application built against the installed package (find_package + one target).
add_test(NAME package.consumer
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/consumer-test" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer"
    "-DVTK_DIR=${VTK_DIR}" -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/RunConsumer.cmake")
set_tests_properties(package.consumer PROPERTIES TIMEOUT 600)
add_subdirectory(Cli)
if (DELAUNAYMLS_USE_PARAVIEW)
  add_subdirectory(Python)
  add_subdirectory(GUI)
elseif (DELAUNAYMLS_WRAP_PYTHON)
  # The Python package on a plain VTK: its vtkmodules come with that VTK.
  get_filename_component(_dmls_vtk_prefix "${VTK_DIR}/../../../.." ABSOLUTE)
  add_test(NAME python.plain_vtk.smooth_sphere
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/PythonVTK/TestSmoothSphere.py")
  set_tests_properties(python.plain_vtk.smooth_sphere PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${DELAUNAYMLS_PYTHON_DESTINATION}:${_dmls_vtk_prefix}/lib/python3/dist-packages;LD_LIBRARY_PATH=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}:${_dmls_vtk_prefix}/lib/x86_64-linux-gnu")
endif ()
