#!/bin/sh
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Re-record the GUI baselines after an intended change of the filters' output:
#   Testing/GUI/update_baselines.sh <build-dir>
# runs the paraview.gui_* tests of that build (they fail on the old baselines),
# copies the views they captured into Testing/GUI/Baseline/ and runs the tests
# again. Look at the new images before committing them.
set -eu
build=${1:?usage: $0 <build-dir>}
here=$(cd "$(dirname "$0")" && pwd)
work="$build/Testing/GUI/work"

# The client writes a view only when it differs from its baseline: start from
# an empty folder so that no stale capture is taken for a new one.
rm -f "$work"/*/*.png
(cd "$build" && ctest -R '^paraview\.gui_' >/dev/null 2>&1) || true
found=0
for image in "$work"/*/*.png; do
  [ -e "$image" ] || continue
  case "$image" in *.diff.png) continue ;; esac
  name=$(basename "$image")
  [ -e "$here/Baseline/$name" ] || echo "new baseline: $name"
  cp "$image" "$here/Baseline/$name"
  [ -e "$here/Baseline/$name.license" ] || printf '%s\n%s\n' \
    '# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors' \
    '# SPDX-License-Identifier: GPL-3.0-or-later' > "$here/Baseline/$name.license"
  echo "updated $name ($(wc -c < "$image") bytes)"
  found=1
done
[ "$found" = 1 ] || echo "every view matches its baseline"
cd "$build" && ctest -R '^paraview\.gui_' --output-on-failure
