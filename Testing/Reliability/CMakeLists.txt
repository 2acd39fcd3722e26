# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Reliability: a soak of the all-in-one filter (memory and repeatability),
# input kinds and shapes beyond Testing/Cxx/TestDegenerateInputs, and the fuzz
# targets of Testing/Fuzz with their corpus and regression inputs.
foreach (_dmls_test TestSoak TestInputKinds)
  add_executable(${_dmls_test} ${_dmls_test}.cxx)
  target_link_libraries(${_dmls_test} PRIVATE DelaunayMLS::DelaunayMLS VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
endforeach ()
add_test(NAME reliability.soak COMMAND TestSoak)
add_test(NAME reliability.input_kinds COMMAND TestInputKinds)
set_tests_properties(reliability.soak reliability.input_kinds PROPERTIES LABELS "reliability"
  TIMEOUT 900)
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../Fuzz" "${CMAKE_CURRENT_BINARY_DIR}/Fuzz")
