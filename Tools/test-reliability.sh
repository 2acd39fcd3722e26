#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
# The reliability job: every C++ and CLI test under AddressSanitizer and
# UndefinedBehaviorSanitizer (LeakSanitizer included), then each fuzz target
# of Testing/Fuzz for a bounded time from its committed corpus. Builds
# build/asan with clang (libFuzzer); installs what it needs. Tools/test.sh
# runs it after the two hosts; it also runs alone.
#
#   bash Tools/test-reliability.sh                    what CI runs
#   FUZZ_SECONDS=600 bash Tools/test-reliability.sh   fuzz longer (seconds per target)
#   SKIP_SANITIZER_TESTS=1 ...                        fuzz only
#   FUZZ_FINDINGS_FAIL=1 ...                          a new fuzzing find fails the job
#
# What the sanitizer build leaves out, and why: the Python, pvpython and GUI
# tests (DELAUNAYMLS_WRAP_PYTHON and DELAUNAYMLS_USE_PARAVIEW are off, so they
# are not even built). They would load the instrumented library into
# uninstrumented interpreters (python3, pvpython, paraview), which needs libasan
# preloaded and turns every allocation those programs and Qt never free into a
# report; the filters they drive are the ones the C++ tests run. The library is
# built against ParaView's VTK 9.2 all the same, as on the main host.
#
# A crash or broken invariant found by a fuzzer is kept in
# build/asan/fuzz-artifacts/; commit it under Testing/Fuzz/regressions/<target>/
# so that it becomes a ctest (fuzz.<target>.regressions) of every build.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=$root/build/asan
fuzz_seconds=${FUZZ_SECONDS:-40}
started=$(date +%s)
elapsed() { echo "$(($(date +%s) - started)) s"; }

# The hosts' packages and test data (idempotent), then the sanitizer and
# fuzzing tool chain: clang, its runtimes (libFuzzer) and llvm-symbolizer.
bash Tools/setup.sh --all
packages=(clang libclang-rt-14-dev llvm-14)
bash Tools/apt-install.sh "${packages[@]}"

echo "== sanitizer build (clang, ASan + UBSan, libFuzzer targets) in build/asan"
san="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# fuzzer-no-link: coverage for libFuzzer in the algorithm layer and the module,
# whose objects the fuzz targets link; the other programs do not use it.
cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_C_FLAGS=$san" "-DCMAKE_CXX_FLAGS=$san -fsanitize=fuzzer-no-link" \
  "-DCMAKE_EXE_LINKER_FLAGS=$san" "-DCMAKE_SHARED_LINKER_FLAGS=$san" \
  "-DCMAKE_MODULE_LINKER_FLAGS=$san" \
  -DDELAUNAYMLS_USE_PARAVIEW=OFF -DDELAUNAYMLS_WRAP_PYTHON=OFF \
  -DDELAUNAYMLS_BUILD_BENCHMARKS=OFF -DDELAUNAYMLS_BUILD_FUZZERS=ON \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  "-DDELAUNAYMLS_TEST_DATA=$root/build/testdata" > "$root/build/asan-configure.log" 2>&1 ||
  { tail -40 "$root/build/asan-configure.log"; exit 1; }
# Everything but the benchmark program, which BUILD_TESTING brings in whatever
# DELAUNAYMLS_BUILD_BENCHMARKS says and which no test runs (its compile is the
# longest of the build).
targets=$(ninja -C "$build" -t targets all |
  awk -F': ' '$2 ~ /^(CXX|C)_(EXECUTABLE|SHARED_LIBRARY|STATIC_LIBRARY|MODULE)_LINKER/ {print $1}' |
  grep -v 'dmls_benchmark$' || true)
[ -n "$targets" ] || targets=all
# The module's wrapping hierarchy is a custom command, not a linker target,
# yet its install rule (package.consumer installs the tree) needs the file.
[ "$targets" = all ] || targets="$targets DelaunayMLS-hierarchy"
# shellcheck disable=SC2086
cmake --build "$build" -j 2 --target $targets > "$root/build/asan-build.log" 2>&1 ||
  { grep -E "error|FAILED" "$root/build/asan-build.log" | head -40; exit 1; }
echo "built ($(elapsed))"

export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export ASAN_OPTIONS="detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0

if [ "${SKIP_SANITIZER_TESTS:-0}" != 1 ]; then
  echo "== C++ and CLI tests under the sanitizers"
  # package.consumer builds an application against the installed library: it
  # must be instrumented too, so its compiler and flags come from the environment.
  (cd "$build" && CC=clang CXX=clang++ CFLAGS="$san" CXXFLAGS="$san" LDFLAGS="$san" \
    ctest -j 2 --output-on-failure --timeout 900) || status=1
  echo "tests done ($(elapsed))"
fi

echo "== fuzzing, $fuzz_seconds s per target, two at a time"
artifacts=$build/fuzz-artifacts
rm -rf "$artifacts"
mkdir -p "$artifacts"
fuzz() {
  local target=$1 max_len=$2 malloc_limit=$3
  shift 3
  local work=$build/fuzz-work/$target
  mkdir -p "$work"
  # New inputs go to the work folder; the committed corpus is only read.
  "$build/bin/dmls_fuzz_$target" -max_total_time="$fuzz_seconds" -timeout=25 \
    -rss_limit_mb=2048 -malloc_limit_mb="$malloc_limit" -max_len="$max_len" \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$@" \
    "$work" "$root/Testing/Fuzz/corpus/$target" > "$build/fuzz-$target.log" 2>&1
}
report() {
  local target=$1 result=$2
  if [ "$result" = 0 ]; then
    echo "dmls_fuzz_$target: $(grep -E '^#[0-9]+.*DONE' "$build/fuzz-$target.log" | tail -1 || true)"
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$target.log" | tr '\n' ' '
    echo
  else
    echo "dmls_fuzz_$target FOUND A PROBLEM (exit $result):"
    grep -vE "^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse|RELOAD)|^[[:space:]]+NEW_FUNC" \
      "$build/fuzz-$target.log" | tail -60
    # New finds of the random exploration are reported and kept as artifacts;
    # they fail the job only on request, so that CI stays deterministic. The
    # gate is the replay of the corpus and of Testing/Fuzz/regressions in the
    # sanitizer ctest step above.
    if [ "${FUZZ_FINDINGS_FAIL:-0}" = 1 ]; then status=1; fi
  fi
}
# The readers get 4 KiB files and may not allocate more than 128 MiB at once
# for them: counts in a header are checked against the file size first.
fuzz ply 4096 128 -dict="$root/Testing/Fuzz/ply.dict" & ply=$!
fuzz xyz 4096 128 -dict="$root/Testing/Fuzz/xyz.dict" & xyz=$!
wait $ply && r_ply=0 || r_ply=$?
wait $xyz && r_xyz=0 || r_xyz=$?
report ply $r_ply
report xyz $r_xyz
fuzz pipeline 8192 2048 & pipeline=$!
fuzz filter 8192 2048 & filter=$!
wait $pipeline && r_pipeline=0 || r_pipeline=$?
wait $filter && r_filter=0 || r_filter=$?
report pipeline $r_pipeline
report filter $r_filter

if compgen -G "$artifacts/*" > /dev/null; then
  echo "inputs that failed (in $artifacts; commit them under Testing/Fuzz/regressions/<target>/):"
  for f in "$artifacts"/*; do
    echo "  $(basename "$f") ($(stat -c %s "$f") bytes)"
    head -c 256 "$f" | od -A d -t x1 | head -8 | sed 's/^/    /'
  done
fi
echo "reliability job: $([ $status = 0 ] && echo passed || echo FAILED) ($(elapsed))"
exit $status
