#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job: set up, build, and smooth the bundled default cloud.
set -euo pipefail
cd "$(dirname "$0")/.."
bash Tools/setup.sh
bash Tools/build.sh paraview > build/paraview-build.log 2>&1 || { tail -50 build/paraview-build.log; exit 1; }
mkdir -p out
build/paraview/bin/delaunaymls Data/noisy_knot.ply -o out/noisy_knot-smoothed.vtp \
  --outliers out/noisy_knot-outliers.vtp --surface out/noisy_knot-surface.vtp
cat <<TEXT

Smoothed points: out/noisy_knot-smoothed.vtp (outliers: out/noisy_knot-outliers.vtp,
smoothed preliminary surface: out/noisy_knot-surface.vtp). To look at them:
  paraview out/noisy_knot-smoothed.vtp out/noisy_knot-outliers.vtp
or, with the plugin: PV_PLUGIN_PATH=$PWD/build/paraview/lib/paraview-5.11/plugins/DelaunayMLSPlugin paraview Data/noisy_knot.ply
then Filters > Point Cloud Cleaning > Delaunay MLS Smoothing.
TEXT
