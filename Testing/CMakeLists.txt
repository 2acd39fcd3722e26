# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Data the tests use: the raw scan in ../shared/data and the ground-truth meshes
# unpacked by .ci/run (Debian's libcgal-demo) into DELAUNAYMLS_TEST_DATA.
set(DELAUNAYMLS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder holding bun000.ply (the raw range scan)")
set(DELAUNAYMLS_TEST_DATA "${CMAKE_BINARY_DIR}/testdata" CACHE PATH
  "Folder holding the ground-truth meshes (triceratops.off, bunny00.off, ...)")

add_subdirectory(Cxx)
add_subdirectory(Cli)
if (DELAUNAYMLS_USE_PARAVIEW)
  add_subdirectory(Python)
  add_subdirectory(GUI)
endif ()
