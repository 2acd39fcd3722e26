# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Python tests: plain Python with the delaunaymls package (python.*) and
# ParaView's pvpython/pvbatch with the plugin (paraview.*).

find_program(DELAUNAYMLS_PVPYTHON NAMES pvpython HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "ParaView's pvpython, for the paraview.* tests")
find_program(DELAUNAYMLS_PVBATCH NAMES pvbatch HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "ParaView's pvbatch, for the paraview.* tests")
# ParaView's vtkmodules, for a plain interpreter that does not see them.
set(_dmls_paraview_pythonpath "")
if (ParaView_PREFIX_PATH AND PARAVIEW_PYTHONPATH)
  set(_dmls_paraview_pythonpath "${ParaView_PREFIX_PATH}/${PARAVIEW_PYTHONPATH}")
endif ()
set(DELAUNAYMLS_PARAVIEW_PYTHONPATH "${_dmls_paraview_pythonpath}" CACHE PATH
  "Folder holding ParaView's vtkmodules package")

set(_dmls_here "${CMAKE_CURRENT_SOURCE_DIR}")
set(_dmls_package_dir "${CMAKE_BINARY_DIR}/${DELAUNAYMLS_PYTHON_DESTINATION}")
set(_dmls_plugin "$<TARGET_FILE:DelaunayMLSPlugin>")
set(_dmls_bunny "${DELAUNAYMLS_SHARED_DATA}/bun000.ply")
set(_dmls_work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${_dmls_work}")

# Plain Python sees the build's package first, then ParaView's vtkmodules.
set(_dmls_python_env "PYTHONPATH=${_dmls_package_dir}:${DELAUNAYMLS_PARAVIEW_PYTHONPATH}")

if (DELAUNAYMLS_WRAP_PYTHON)
  add_test(NAME python.plugin_xml_defaults
    COMMAND "${Python3_EXECUTABLE}" "${_dmls_here}/TestPluginXMLDefaults.py"
            "${PROJECT_SOURCE_DIR}/Plugin/DelaunayMLS.xml")
  add_test(NAME python.plugin_xml_hints
    COMMAND "${Python3_EXECUTABLE}" "${_dmls_here}/TestPluginXMLDefaults.py" --hints
            "${PROJECT_SOURCE_DIR}/Plugin/DelaunayMLS.xml")

  foreach (_check IN ITEMS smoothing outliers normals)
    add_test(NAME python.sphere_${_check}
      COMMAND "${Python3_EXECUTABLE}" "${_dmls_here}/TestSphereAccuracy.py" ${_check})
  endforeach ()

  add_test(NAME python.default_cloud_outliers
    COMMAND "${Python3_EXECUTABLE}" "${_dmls_here}/TestDefaultCloud.py" "${PROJECT_SOURCE_DIR}/Data/noisy_knot.ply")

  foreach (_filter IN ITEMS smoothing classifier preliminary_surface kernel_mls)
    add_test(NAME python.progress_abort.${_filter}
      COMMAND "${Python3_EXECUTABLE}" "${_dmls_here}/TestProgressAbort.py" ${_filter})
  endforeach ()

  set(_dmls_python_tests python.plugin_xml_defaults python.plugin_xml_hints
    python.sphere_smoothing python.sphere_outliers python.sphere_normals python.default_cloud_outliers
    python.progress_abort.smoothing python.progress_abort.classifier
    python.progress_abort.preliminary_surface python.progress_abort.kernel_mls)
  set_tests_properties(${_dmls_python_tests} PROPERTIES
    ENVIRONMENT "${_dmls_python_env}"
    LABELS "python"
    TIMEOUT 120)
  # The 100K-point runs use both cores: keep them apart.
  set_tests_properties(python.progress_abort.smoothing python.progress_abort.classifier
    python.progress_abort.preliminary_surface python.progress_abort.kernel_mls
    PROPERTIES RESOURCE_LOCK delaunaymls_cores)
endif ()

if (DELAUNAYMLS_PVPYTHON)
  add_test(NAME paraview.pvpython_proxies
    COMMAND "${DELAUNAYMLS_PVPYTHON}" --force-offscreen-rendering "${_dmls_here}/TestPluginProxies.py"
            --plugin "${_dmls_plugin}" --data "${_dmls_bunny}" --temp "${_dmls_work}/proxies"
            --python-package "${_dmls_package_dir}")
  set_tests_properties(paraview.pvpython_proxies PROPERTIES LABELS "paraview" TIMEOUT 120)
  # The user examples run as documented (no screenshot: no display needed) on
  # the default cloud, each writing its main output.
  foreach (_example IN ITEMS big_ball_classifier preliminary_surface kernel_mls delaunay_mls_smoothing)
    add_test(NAME paraview.example.${_example}
      COMMAND "${DELAUNAYMLS_PVPYTHON}" --force-offscreen-rendering
              "${PROJECT_SOURCE_DIR}/Examples/${_example}.py" --plugin "${_dmls_plugin}"
              --output "${_dmls_work}/example_${_example}.vtp")
    set_tests_properties(paraview.example.${_example} PROPERTIES
      LABELS "paraview;examples" TIMEOUT 120
      FAIL_REGULAR_EXPRESSION "Traceback;ERR\\|")
  endforeach ()
else ()
  message(STATUS "DelaunayMLS: pvpython not found, the paraview.pvpython_proxies and example tests are not added")
endif ()

if (DELAUNAYMLS_PVBATCH)
  add_test(NAME paraview.pvbatch_smooth_file
    COMMAND "${DELAUNAYMLS_PVBATCH}" --force-offscreen-rendering "${_dmls_here}/TestBatchSmoothFile.py"
            --plugin "${_dmls_plugin}" "${_dmls_bunny}" "${_dmls_work}/bun000_smoothed.vtp")
  set_tests_properties(paraview.pvbatch_smooth_file PROPERTIES LABELS "paraview" TIMEOUT 120)
else ()
  message(STATUS "DelaunayMLS: pvbatch not found, paraview.pvbatch_smooth_file is not added")
endif ()
