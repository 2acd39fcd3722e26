# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets (added by Testing/Reliability). With DELAUNAYMLS_BUILD_FUZZERS
# (clang) each target is a libFuzzer program; otherwise it is built with
# FuzzReplay.cxx, which runs the files it is given. Either way the committed
# seed corpus and the regression inputs are ctests of every build.
#   dmls_fuzz_ply       the PLY reader of delaunaymls (Apps/PLYFile.cxx)
#   dmls_fuzz_xyz       the text reader of delaunaymls (Apps/XYZFile.cxx)
#   dmls_fuzz_pipeline  dmls::SmoothPointCloud, the algorithm layer
#   dmls_fuzz_filter    vtkDelaunayMLSSmoothing, the all-in-one VTK filter
option(DELAUNAYMLS_BUILD_FUZZERS "Build the fuzz targets as libFuzzer programs (clang only)" OFF)
if (DELAUNAYMLS_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DELAUNAYMLS_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif ()

set(_fuzz_apps "${PROJECT_SOURCE_DIR}/Apps")
set(_fuzz_core "${PROJECT_SOURCE_DIR}/Filters/Core")

function(dmls_fuzz_target name)
  add_executable(${name} ${ARGN} FuzzSupport.cxx)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  if (DELAUNAYMLS_BUILD_FUZZERS)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else ()
    target_sources(${name} PRIVATE FuzzReplay.cxx)
  endif ()
endfunction()

# The readers are compiled in by path, as delaunaymls compiles them.
dmls_fuzz_target(dmls_fuzz_ply FuzzPLYReader.cxx FuzzCloud.cxx
  "${_fuzz_apps}/PLYFile.cxx" "${_fuzz_apps}/FileBytes.cxx" "${_fuzz_apps}/NumberText.cxx")
dmls_fuzz_target(dmls_fuzz_xyz FuzzXYZReader.cxx FuzzCloud.cxx
  "${_fuzz_apps}/XYZFile.cxx" "${_fuzz_apps}/FileBytes.cxx" "${_fuzz_apps}/NumberText.cxx")
foreach (_target dmls_fuzz_ply dmls_fuzz_xyz)
  target_include_directories(${_target} PRIVATE "${_fuzz_apps}")
  target_link_libraries(${_target} PRIVATE VTK::CommonCore VTK::CommonDataModel)
endforeach ()

dmls_fuzz_target(dmls_fuzz_pipeline FuzzSmoothPointCloud.cxx FuzzCloudInput.cxx)
target_link_libraries(dmls_fuzz_pipeline PRIVATE DelaunayMLSCore)

# The filter target uses the parameter structs of the algorithm layer (headers
# only): linking its objects next to the module's copy would define them twice.
dmls_fuzz_target(dmls_fuzz_filter FuzzSmoothingFilter.cxx FuzzCloudInput.cxx)
target_include_directories(dmls_fuzz_filter PRIVATE "${_fuzz_core}")
target_link_libraries(dmls_fuzz_filter PRIVATE DelaunayMLS::DelaunayMLS VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel)

# libFuzzer runs a folder as a corpus: -runs=0 executes each input once and
# stops. The replay driver ignores the option and runs the folder's files.
#   corpus/<target>       the seeds (make_seeds.py)
#   regressions/<target>  inputs that once crashed or broke an invariant
#   known-bugs/<target>   inputs of bugs not fixed yet: run with DMLS_FUZZ_STRICT
#                         (the targets then check those bugs too), disabled
#                         until fixed; enable the test with the fix.
foreach (_name ply xyz pipeline filter)
  foreach (_set corpus regressions known-bugs)
    set(_dir "${CMAKE_CURRENT_SOURCE_DIR}/${_set}/${_name}")
    if (IS_DIRECTORY "${_dir}")
      set(_test fuzz.${_name}.${_set})
      add_test(NAME ${_test} COMMAND dmls_fuzz_${_name} -runs=0 "${_dir}")
      set_tests_properties(${_test} PROPERTIES LABELS "fuzz" TIMEOUT 600)
      if (_set STREQUAL "known-bugs")
        set_tests_properties(${_test} PROPERTIES LABELS "fuzz;known-bug"
          ENVIRONMENT "DMLS_FUZZ_STRICT=1" DISABLED TRUE)
      endif ()
    endif ()
  endforeach ()
endforeach ()
