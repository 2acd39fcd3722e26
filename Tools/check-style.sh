#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The house rules: clang-format, no VTK in the algorithm layer, no CGAL/Eigen
# in public headers, no `using namespace` in headers, SPDX headers everywhere.
set -uo pipefail
cd "$(dirname "$0")/.."
fail=0
sources=$(git ls-files '*.h' '*.cxx' | grep -v '^Testing/Cli/Data/')
if ! clang-format --dry-run -Werror $sources 2>/dev/null; then
  echo "clang-format: these files need formatting:"
  for f in $sources; do clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || echo "  $f"; done
  fail=1
fi
if grep -lE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]vtk' Filters/Core/*.h Filters/Core/*.cxx; then
  echo "the algorithm layer (Filters/Core) includes VTK"; fail=1
fi
if grep -lE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](CGAL|Eigen|dmls)' Filters/vtk*.h | grep -v Conversion; then
  echo "a public header shows CGAL, Eigen or the algorithm layer"; fail=1
fi
if git ls-files '*.h' | xargs grep -lE '^[[:space:]]*using[[:space:]]+namespace'; then
  echo "'using namespace' in a header"; fail=1
fi
for f in $(git ls-files '*.h' '*.cxx' '*.py' '*.cmake' 'CMakeLists.txt' '*/CMakeLists.txt' '*.xml' '*.sh' .ci/run); do
  grep -q 'SPDX-License-Identifier: GPL-3.0-or-later' "$f" || { echo "no SPDX header: $f"; fail=1; }
done
[ $fail = 0 ] && echo "house rules: ok"
exit $fail
