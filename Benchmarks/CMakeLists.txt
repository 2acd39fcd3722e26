# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmark links the algorithm layer directly (no VTK) plus CGAL's peers.
find_package(TBB QUIET)
add_library(DelaunayMLSBenchmarkCases STATIC BenchmarkCases.cxx)
target_link_libraries(DelaunayMLSBenchmarkCases PUBLIC DelaunayMLSCore)
target_include_directories(DelaunayMLSBenchmarkCases PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(dmls_benchmark dmls_benchmark.cxx)
target_link_libraries(dmls_benchmark PRIVATE DelaunayMLSBenchmarkCases)
if (TARGET CGAL::TBB_support)
  target_link_libraries(dmls_benchmark PRIVATE CGAL::TBB_support)
endif ()
