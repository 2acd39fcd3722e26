# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The algorithm layer. It must not include VTK (checked by .ci/run).
add_library(DelaunayMLSCore OBJECT
  dmlsBigBallClassifier.cxx
  dmlsCoconeSurface.cxx
  dmlsDelaunay.cxx
  dmlsFloatingPoints.cxx
  dmlsKdTree.cxx
  dmlsKernelMLS.cxx
  dmlsLocalFit.cxx
  dmlsMlsParameters.cxx
  dmlsNoiseEstimate.cxx
  dmlsNormalOrientation.cxx
  dmlsParallel.cxx
  dmlsPipeline.cxx
  dmlsPreparedCloud.cxx
  dmlsSelection.cxx
  dmlsSideTests.cxx)
target_include_directories(DelaunayMLSCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(DelaunayMLSCore PUBLIC CGAL::CGAL Eigen3::Eigen Threads::Threads)
# With TBB, CGAL inserts the points of the Delaunay triangulations on all cores.
find_package(TBB CONFIG QUIET)
if (TBB_FOUND)
  target_link_libraries(DelaunayMLSCore PUBLIC TBB::tbb TBB::tbbmalloc)
  target_compile_definitions(DelaunayMLSCore PUBLIC CGAL_LINKED_WITH_TBB NOMINMAX)
  message(STATUS "DelaunayMLS: TBB ${TBB_VERSION}: parallel Delaunay insertion")
else ()
  message(STATUS "DelaunayMLS: TBB not found: sequential Delaunay insertion")
endif ()
# CGAL's exact constructions are only used on near-flat cells; keep the build lean.
target_compile_definitions(DelaunayMLSCore PUBLIC CGAL_DISABLE_ROUNDING_MATH_CHECK)
