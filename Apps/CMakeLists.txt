# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The file formats and message handling of the program live in a static
# library so the tests in Testing/Cli can check files with the same code.
add_library(delaunaymls_cli STATIC
  CommandLine.cxx
  FileBytes.cxx
  NumberText.cxx
  PLYFile.cxx
  PointCloudIO.cxx
  VTKMessages.cxx
  XYZFile.cxx)
target_include_directories(delaunaymls_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(delaunaymls_cli
  PUBLIC DelaunayMLS::DelaunayMLS VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::IOLegacy VTK::IOXML)

add_executable(delaunaymls delaunaymls.cxx)
target_compile_definitions(delaunaymls PRIVATE DELAUNAYMLS_VERSION="${PROJECT_VERSION}")
target_link_libraries(delaunaymls PRIVATE delaunaymls_cli DelaunayMLS::DelaunayMLS
  VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML)
install(TARGETS delaunaymls RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
