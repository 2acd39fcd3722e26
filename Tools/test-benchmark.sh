#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The benchmark's quick mode as a smoke test (called by Tools/test.sh after the
# ParaView host is built): its own set-up (Benchmarks/setup.sh, PCL included),
# a couple of small cases through every tool, the report and plots into
# build/benchmark/quick. Fails when a run crashes or a part produces no rows;
# asserts nothing about time or accuracy.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build="${DELAUNAYMLS_BENCHMARK_BUILD:-$root/build/paraview}"
if [ ! -x "$build/bin/dmls_benchmark" ]; then
  echo "test-benchmark: $build/bin/dmls_benchmark is missing (run Tools/build.sh paraview)" >&2
  exit 1
fi
bash Benchmarks/setup.sh
out="$root/build/benchmark/quick"
rm -rf "$out"
/usr/bin/python3 Benchmarks/run.py --quick --skip-setup --no-build --build "$build" --output "$out"

/usr/bin/python3 - "$out" "$root/../shared/data/bun000.ply" <<'EOF'
import csv, os, sys
out, scan = sys.argv[1], sys.argv[2]
wanted = {"grid.tsv": 1, "dense.tsv": 1, "scaling.tsv": 1, "sweep.tsv": 1, "scan.tsv": int(os.path.exists(scan))}
failed = False
for name, needed in wanted.items():
    path = os.path.join(out, name)
    lines = [l for l in open(path) if not l.startswith("#")] if os.path.exists(path) else []
    rows = list(csv.DictReader(lines, delimiter="\t"))
    ok = [r for r in rows if r["status"] == "ok"]
    # Accuracy is measured on the first of repeated runs; Delaunay has none.
    first = [r for r in ok if r["repeat"] == "0" and r["method"] != "delaunay"]
    measured = [r for r in first if r["move_median"] not in ("", None)]
    print("test-benchmark: %s: %d rows, %d ok, %d of %d measured" % (name, len(rows), len(ok),
                                                                     len(measured), len(first)))
    if needed and (not ok or len(ok) != len(rows) or not first or len(measured) != len(first)):
        failed = True
for name in ("report.md", "details.md", "error_vs_noise.png", "time_vs_size.png",
             "pcl_radius_sweep.png"):
    if not os.path.exists(os.path.join(out, name)) or os.path.getsize(os.path.join(out, name)) == 0:
        print("test-benchmark: %s was not written" % name)
        failed = True
sys.exit(1 if failed else 0)
EOF
echo "test-benchmark: ok (report in build/benchmark/quick/report.md)"
