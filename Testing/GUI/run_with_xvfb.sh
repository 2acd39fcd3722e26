#!/bin/sh
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
#
# run_with_xvfb.sh <xvfb-run> <attempts> <command> [arguments...]
# Runs the command on a fresh Xvfb display (1280x800x24). When the display is
# not usable (another Xvfb took the number, or the server was slow to start on
# a loaded machine) the attempt is repeated; the output of the last attempt is
# printed and its exit code returned.
set -u
xvfb_run=$1
attempts=$2
shift 2
log=$(mktemp "${TMPDIR:-/tmp}/dmls_gui.XXXXXX")
attempt=1
while :; do
  "$xvfb_run" -a -n 4400 -s "-screen 0 1280x800x24" "$@" >"$log" 2>&1
  status=$?
  if [ "$attempt" -lt "$attempts" ] &&
     grep -q -E "bad X server connection|Xvfb failed to start|cannot open display|Could not open display" "$log"; then
    echo "run_with_xvfb.sh: display unusable on attempt $attempt, retrying"
    attempt=$((attempt + 1))
    sleep 2
    continue
  fi
  cat "$log"
  rm -f "$log"
  exit "$status"
done
