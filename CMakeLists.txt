# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
# C is needed by the MPI and HDF5 probes of ParaView's package configuration.
project(DelaunayMLS VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
include(CTest)

option(DELAUNAYMLS_USE_PARAVIEW "Build against ParaView's VTK and build the ParaView plugin" ON)
option(DELAUNAYMLS_WRAP_PYTHON "Build the delaunaymls Python package" ON)
option(DELAUNAYMLS_BUILD_BENCHMARKS "Build the accuracy and speed benchmark" ON)
# A VTK module inside a plugin must be a shared library of its own.
set(BUILD_SHARED_LIBS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed programs and libraries find each other and the project's VTK.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

set(_vtk_components CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  FiltersCore FiltersGeneral IOCore IOLegacy IOPLY IOXML)
if (DELAUNAYMLS_WRAP_PYTHON)
  list(APPEND _vtk_components WrappingPythonCore Python)
endif ()

if (DELAUNAYMLS_USE_PARAVIEW)
  # A component-less find_package(ParaView) asks for GDAL, Qt, HDF5... the
  # plugin needs none of them; MPI must be found first for ParaView's own config.
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(ParaView REQUIRED COMPONENTS RemotingServerManager VTKExtensionsCore)
  find_package(VTK REQUIRED COMPONENTS ${_vtk_components})
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${_vtk_components})
endif ()
message(STATUS "DelaunayMLS: VTK ${VTK_VERSION} from ${VTK_DIR}")

find_package(CGAL REQUIRED)
# VTK's and ParaView's FindEigen3 modules shadow Eigen's own package config.
find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

# The algorithm layer: CGAL + Eigen, no VTK. Object files shared by the module,
# the tests of the layer and the benchmark.
add_subdirectory(Filters/Core)

# vtk_module_build adds the folder holding vtk.module as a subdirectory whose
# binary directory mirrors its source path, which collides with the project
# root. The root vtk.module therefore is copied into a generated module folder
# whose CMakeLists includes the real module description from Filters/.
set(_dmls_module_dir "${CMAKE_BINARY_DIR}/DelaunayMLSModule")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/vtk.module" "${_dmls_module_dir}/vtk.module" COPYONLY)
file(WRITE "${_dmls_module_dir}/CMakeLists.txt.in"
  "# Generated: the module is described in Filters/Module.cmake.\ninclude(\"@PROJECT_SOURCE_DIR@/Filters/Module.cmake\")\n")
configure_file("${_dmls_module_dir}/CMakeLists.txt.in" "${_dmls_module_dir}/CMakeLists.txt" @ONLY)

vtk_module_scan(
  MODULE_FILES "${_dmls_module_dir}/vtk.module"
  REQUEST_MODULES DelaunayMLS::DelaunayMLS
  PROVIDES_MODULES _dmls_modules
  ENABLE_TESTS OFF)

vtk_module_build(
  MODULES ${_dmls_modules}
  INSTALL_EXPORT DelaunayMLS
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DelaunayMLS"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/DelaunayMLS"
  LIBRARY_NAME_SUFFIX ""
  VERSION ${PROJECT_VERSION}
  SOVERSION 0)

if (DELAUNAYMLS_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  vtk_module_python_default_destination(DELAUNAYMLS_PYTHON_DESTINATION)
  vtk_module_wrap_python(
    MODULES ${_dmls_modules}
    TARGET DelaunayMLS::Python
    PYTHON_PACKAGE delaunaymls
    MODULE_DESTINATION "${DELAUNAYMLS_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DelaunayMLS"
    INSTALL_EXPORT DelaunayMLSPython
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  set(_dmls_python_package "${CMAKE_BINARY_DIR}/${DELAUNAYMLS_PYTHON_DESTINATION}/delaunaymls")
  configure_file(Filters/Python/__init__.py "${_dmls_python_package}/__init__.py" COPYONLY)
  install(FILES Filters/Python/__init__.py DESTINATION "${DELAUNAYMLS_PYTHON_DESTINATION}/delaunaymls")
endif ()

if (DELAUNAYMLS_USE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    ENABLE_BY_DEFAULT ON
    PROVIDES_PLUGINS _dmls_plugins)
  paraview_plugin_build(
    PLUGINS ${_dmls_plugins}
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS_FILE_NAME "delaunaymls.plugins.xml"
    AUTOLOAD ${_dmls_plugins}
    INSTALL_EXPORT DelaunayMLSPlugins
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DelaunayMLS"
    TARGET DelaunayMLS::Plugins)
endif ()

add_subdirectory(Apps)

# The package configuration for find_package(DelaunayMLS).
include(CMakePackageConfigHelpers)
configure_package_config_file(CMake/DelaunayMLSConfig.cmake.in
  "${CMAKE_BINARY_DIR}/DelaunayMLSConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DelaunayMLS")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/DelaunayMLSConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/DelaunayMLSConfig.cmake"
  "${CMAKE_BINARY_DIR}/DelaunayMLSConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/DelaunayMLS")

# The benchmark's ground-truth cases are shared with the accuracy tests.
if (DELAUNAYMLS_BUILD_BENCHMARKS OR BUILD_TESTING)
  add_subdirectory(Benchmarks)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
