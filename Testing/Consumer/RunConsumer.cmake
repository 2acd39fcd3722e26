# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DVTK_DIR=... -P RunConsumer.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/install"
  RESULT_VARIABLE result OUTPUT_QUIET)
if (result)
  message(FATAL_ERROR "install failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${WORK_DIR}/install" "-DVTK_DIR=${VTK_DIR}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "configuring the consumer failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "building the consumer failed")
endif ()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "the consumer failed")
endif ()
