# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(delaunaymls delaunaymls.cxx PointCloudIO.cxx)
target_link_libraries(delaunaymls PRIVATE DelaunayMLS::DelaunayMLS
  VTK::CommonCore VTK::CommonDataModel VTK::IOPLY VTK::IOXML VTK::IOLegacy)
install(TARGETS delaunaymls RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
