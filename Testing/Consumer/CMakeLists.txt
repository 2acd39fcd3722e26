# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# A minimal VTK application using the installed DelaunayMLS package; built by
# the package.consumer test against an install tree.
cmake_minimum_required(VERSION 3.16)
project(DelaunayMLSConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(DelaunayMLS REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE DelaunayMLS::DelaunayMLS)
