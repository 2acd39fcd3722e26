#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# Configures and builds one host into build/<host>:
#   Tools/build.sh paraview   ParaView 5.11's VTK 9.2: module, Python package, plugin, CLI
#   Tools/build.sh vtk91      Debian's VTK 9.1 (unpacked by Tools/setup.sh --all): module, Python, CLI
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
host=${1:-paraview}
shift || true
args=(-G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  "-DDELAUNAYMLS_TEST_DATA=$root/build/testdata" "$@")
case "$host" in
  paraview) ;;
  vtk91) args+=(-DDELAUNAYMLS_USE_PARAVIEW=OFF
    "-DVTK_DIR=$root/build/vtk91/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1") ;;
  *) echo "unknown host $host (paraview or vtk91)" >&2; exit 2 ;;
esac
cmake -S "$root" -B "$root/build/$host" "${args[@]}"
cmake --build "$root/build/$host" -j "$(nproc)"
