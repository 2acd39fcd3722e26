# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# GUI tests: ParaView's client replays a recorded XML session (pqEventPlayer
# commands) with the plugin autoloaded, and compares views with the PNG
# baselines in Baseline/. Under Xvfb, since the client needs a display
# (run_with_xvfb.sh retries when the display cannot be opened).

find_program(DELAUNAYMLS_PARAVIEW_CLIENT NAMES paraview HINTS "${ParaView_PREFIX_PATH}/bin"
  DOC "ParaView's Qt client, for the paraview.gui_* tests")
find_program(DELAUNAYMLS_XVFB_RUN NAMES xvfb-run DOC "xvfb-run, to give the GUI tests a display")

if (NOT DELAUNAYMLS_PARAVIEW_CLIENT OR NOT DELAUNAYMLS_XVFB_RUN)
  message(STATUS "DelaunayMLS: paraview or xvfb-run not found, the paraview.gui_* tests are not added")
  return ()
endif ()

set(_dmls_gui_work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${_dmls_gui_work}")

# name: ctest name suffix; script: XML session in this folder.
function (_dmls_add_gui_test name script)
  set(_dir "${_dmls_gui_work}/${name}")
  file(MAKE_DIRECTORY "${_dir}")
  add_test(NAME paraview.gui_${name}
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_with_xvfb.sh" "${DELAUNAYMLS_XVFB_RUN}" 3
            "${DELAUNAYMLS_PARAVIEW_CLIENT}" --dr
            "--data-directory=${DELAUNAYMLS_SHARED_DATA}"
            "--baseline-directory=${CMAKE_CURRENT_SOURCE_DIR}/Baseline"
            "--test-directory=${_dir}"
            "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/${script}"
            --exit)
  # A failed comparison or a missing widget does not change the exit code of
  # the client: its messages decide.
  set_tests_properties(paraview.gui_${name} PROPERTIES
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:DelaunayMLSPlugin>;XDG_RUNTIME_DIR=${_dir}"
    FAIL_REGULAR_EXPRESSION "event FAILED;ImageNotFound;Couldn't find object;Segmentation fault"
    LABELS "paraview;gui"
    TIMEOUT 180
    RESOURCE_LOCK delaunaymls_display)
endfunction ()

_dmls_add_gui_test(smoothing_menu DelaunayMLSSmoothingMenu.xml)
