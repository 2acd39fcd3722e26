# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs one command and checks its exit status, its output and the files it
# leaves. Lists are separated by '|' (CTest would split ';').
#
#   COMMAND        the command line
#   WORKDIR        folder to run in; CLEAN=1 empties it first
#   COPY           files "SOURCE>NAME" copied into WORKDIR before the run
#   UNREADABLE     a file in WORKDIR whose permissions are removed before the run
#   EXPECT         "success" (exit 0), "failure" (exit 1), "usage" (exit 2)
#   STDOUT_HAS     strings that must appear in stdout
#   STDOUT_EMPTY   1: nothing may be printed on stdout
#   STDERR_HAS     strings that must appear in stderr
#   STDERR_LACKS   strings that must not appear in stderr
#   ONE_LINE_ERROR 1: stderr must be the single line "delaunaymls: error: ..."
#   PREFIXED       1: every line of stderr must start with "delaunaymls: "
#   EXISTS         files that must exist afterwards
#   ABSENT         files that must not exist afterwards
#   THEN, THEN2    further commands (checks) that must exit 0
#   SKIP_IF_ROOT   1: print "skipped" and stop when run by root, who reads any
#                  file (the test sets SKIP_REGULAR_EXPRESSION)
cmake_minimum_required(VERSION 3.16)

function(split out text)
  string(REPLACE "|" ";" list "${text}")
  set(${out} "${list}" PARENT_SCOPE)
endfunction()

function(fail message)
  message(FATAL_ERROR "${message}\n--- command: ${COMMAND}\n--- exit: ${rc}\n"
    "--- stdout:\n${out}\n--- stderr:\n${err}")
endfunction()

if (SKIP_IF_ROOT)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if (uid STREQUAL "0")
    message("running as root: file permissions do not apply, skipped")
    return()
  endif ()
endif ()

if (CLEAN)
  file(REMOVE_RECURSE "${WORKDIR}")
endif ()
file(MAKE_DIRECTORY "${WORKDIR}")
split(items "${COPY}")
foreach (item IN LISTS items)
  string(REPLACE ">" ";" pair "${item}")
  list(GET pair 0 source)
  list(GET pair 1 name)
  configure_file("${source}" "${WORKDIR}/${name}" COPYONLY)
endforeach ()
if (UNREADABLE)
  execute_process(COMMAND chmod 000 "${WORKDIR}/${UNREADABLE}")
endif ()

split(command "${COMMAND}")
execute_process(COMMAND ${command}
  WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

if (EXPECT STREQUAL "success")
  set(wanted 0)
elseif (EXPECT STREQUAL "usage")
  set(wanted 2)
else ()
  set(wanted 1)
endif ()
if (NOT rc STREQUAL "${wanted}")
  fail("exit status ${rc}, expected ${wanted}")
endif ()

split(items "${STDOUT_HAS}")
foreach (item IN LISTS items)
  string(FIND "${out}" "${item}" at)
  if (at EQUAL -1)
    fail("stdout lacks '${item}'")
  endif ()
endforeach ()
if (STDOUT_EMPTY AND NOT out STREQUAL "")
  fail("stdout is not empty")
endif ()
split(items "${STDERR_HAS}")
foreach (item IN LISTS items)
  string(FIND "${err}" "${item}" at)
  if (at EQUAL -1)
    fail("stderr lacks '${item}'")
  endif ()
endforeach ()
split(items "${STDERR_LACKS}")
foreach (item IN LISTS items)
  string(FIND "${err}" "${item}" at)
  if (NOT at EQUAL -1)
    fail("stderr has '${item}'")
  endif ()
endforeach ()
if (ONE_LINE_ERROR)
  if (NOT err MATCHES "^delaunaymls: error: [^\n]+\n$")
    fail("stderr is not one 'delaunaymls: error: ...' line")
  endif ()
endif ()

if (PREFIXED)
  string(REGEX REPLACE "\n$" "" lines "${err}")
  string(REPLACE "\n" ";" lines "${lines}")
  foreach (line IN LISTS lines)
    if (NOT line MATCHES "^delaunaymls: ")
      fail("a line of stderr does not start with 'delaunaymls: ': ${line}")
    endif ()
  endforeach ()
endif ()

split(items "${EXISTS}")
foreach (item IN LISTS items)
  if (NOT EXISTS "${WORKDIR}/${item}" AND NOT EXISTS "${item}")
    fail("'${item}' was not written")
  endif ()
endforeach ()
split(items "${ABSENT}")
foreach (item IN LISTS items)
  if (EXISTS "${WORKDIR}/${item}")
    fail("'${item}' exists")
  endif ()
endforeach ()
# No temporary file may survive, success or failure.
file(GLOB leftovers "${WORKDIR}/.*.tmp*")
if (leftovers)
  fail("temporary files left: ${leftovers}")
endif ()

foreach (then IN ITEMS "${THEN}" "${THEN2}")
  if (then)
    split(check "${then}")
    execute_process(COMMAND ${check}
      WORKING_DIRECTORY "${WORKDIR}"
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if (NOT rc EQUAL 0)
      set(COMMAND "${then}")
      fail("check failed")
    endif ()
  endif ()
endforeach ()
