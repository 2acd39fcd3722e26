#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# All tests: set-up, both hosts built and tested with ctest, the install
# consumer, the benchmark's quick mode, and the house rules.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
bash Tools/setup.sh --all
status=0

echo "== house rules"
bash Tools/check-style.sh || status=1

echo "== ParaView host (VTK 9.2)"
bash Tools/build.sh paraview > build/paraview-build.log 2>&1 || { tail -80 build/paraview-build.log; exit 1; }
(cd build/paraview && ctest --output-on-failure -j 2 --timeout 900) || status=1

echo "== plain VTK 9.1 host"
bash Tools/build.sh vtk91 > build/vtk91-build.log 2>&1 || { tail -80 build/vtk91-build.log; exit 1; }
(cd build/vtk91 && LD_LIBRARY_PATH="$root/build/vtk91/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  ctest --output-on-failure -j 2 --timeout 900) || status=1

# Jobs with their own set-up: the sanitizer and fuzzing job, the benchmark's quick mode.
for job in Tools/test-reliability.sh Tools/test-benchmark.sh; do
  if [ -f "$job" ]; then
    echo "== $job"
    bash "$job" || status=1
  fi
done

exit $status
