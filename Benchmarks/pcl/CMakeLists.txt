# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The PCL peer of the benchmark, a project of its own: Debian's PCL headers
# cannot be installed next to ParaView (libpcl-dev needs libvtk9-dev), so
# Benchmarks/setup.sh unpacks them into a private prefix and links the
# installed runtime libraries through unversioned links in a private folder.
#   cmake -S Benchmarks/pcl -B build/benchmark/pcl-build \
#     -DPCL_INCLUDE_DIR=<prefix>/usr/include/pcl-1.13 -DPCL_LIBRARY_DIR=<folder of libpcl_*.so>
cmake_minimum_required(VERSION 3.16)
project(DelaunayMLSPclPeer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif ()

set(PCL_INCLUDE_DIR "" CACHE PATH "folder holding pcl/point_types.h")
set(PCL_LIBRARY_DIR "" CACHE PATH "folder holding libpcl_common.so and friends")
if (NOT EXISTS "${PCL_INCLUDE_DIR}/pcl/point_types.h")
  message(FATAL_ERROR "PCL_INCLUDE_DIR=${PCL_INCLUDE_DIR} has no pcl/point_types.h")
endif ()
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Threads REQUIRED)
set(_libraries)
foreach (_name surface filters search kdtree octree common)
  find_library(PCL_${_name}_LIBRARY NAMES pcl_${_name} PATHS "${PCL_LIBRARY_DIR}" NO_DEFAULT_PATH)
  if (NOT PCL_${_name}_LIBRARY)
    message(FATAL_ERROR "libpcl_${_name}.so not found in PCL_LIBRARY_DIR=${PCL_LIBRARY_DIR}")
  endif ()
  list(APPEND _libraries "${PCL_${_name}_LIBRARY}")
endforeach ()

add_executable(dmls_pcl_peer dmls_pcl_peer.cxx)
target_include_directories(dmls_pcl_peer PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/.." "${PCL_INCLUDE_DIR}")
target_link_libraries(dmls_pcl_peer PRIVATE ${_libraries} Eigen3::Eigen Threads::Threads)
