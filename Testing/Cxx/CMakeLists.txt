# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Tests of the algorithm layer alone (no VTK).
add_executable(TestCoreAccuracy TestCoreAccuracy.cxx)
target_link_libraries(TestCoreAccuracy PRIVATE DelaunayMLSBenchmarkCases)
# In four parts that run side by side. Under the sanitizers a part takes 15-20
# times its 15-50 s, hence a timeout of its own above the runs' 900 s.
foreach (_part inward triceratops bunny00 larger)
  add_test(NAME core.accuracy.${_part}
    COMMAND TestCoreAccuracy "${DELAUNAYMLS_TEST_DATA}/meshes" ${_part})
  set_tests_properties(core.accuracy.${_part} PROPERTIES TIMEOUT 1800)
endforeach ()
add_executable(TestCoreSearch TestCoreSearch.cxx)
target_link_libraries(TestCoreSearch PRIVATE DelaunayMLSCore)
add_test(NAME core.search COMMAND TestCoreSearch)
add_executable(TestCoreThinSlab TestCoreThinSlab.cxx)
target_link_libraries(TestCoreThinSlab PRIVATE DelaunayMLSCore)
add_test(NAME core.thin_slab COMMAND TestCoreThinSlab)
add_executable(TestCoreNoiseEstimate TestCoreNoiseEstimate.cxx)
target_link_libraries(TestCoreNoiseEstimate PRIVATE DelaunayMLSCore)
add_test(NAME core.noise_estimate COMMAND TestCoreNoiseEstimate)
add_executable(TestCoreSparseOutliers TestCoreSparseOutliers.cxx)
target_link_libraries(TestCoreSparseOutliers PRIVATE DelaunayMLSCore)
add_test(NAME core.sparse_outliers COMMAND TestCoreSparseOutliers)
add_executable(TestCoreIsolatedMovers TestCoreIsolatedMovers.cxx)
target_link_libraries(TestCoreIsolatedMovers PRIVATE DelaunayMLSCore)
add_test(NAME core.isolated_movers COMMAND TestCoreIsolatedMovers)

# Tests of the VTK filters.
foreach (_dmls_test TestFilters TestDegenerateInputs)
  add_executable(${_dmls_test} ${_dmls_test}.cxx)
  target_link_libraries(${_dmls_test} PRIVATE DelaunayMLS::DelaunayMLS VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
endforeach ()
add_test(NAME vtk.filters COMMAND TestFilters)
add_test(NAME vtk.degenerate_inputs COMMAND TestDegenerateInputs)
