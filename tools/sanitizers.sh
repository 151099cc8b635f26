#!/usr/bin/env bash
# CI step (issue 7): model + CLI built with AddressSanitizer + UBSan (gcc, leak detection on,
# preset asan -> build-asan/) and their tests run under it (labels unit and cli: the model unit
# tests, the fuzz-corpus replays and the CLI tests; no GUI: UI tests and their timing
# assertions are never run under sanitizers). Then a clang build of the same (preset clang),
# since gcc and clang each reject code the other accepts, and a short deterministic libFuzzer
# run of both fuzz targets (preset fuzz; the 10-minute runs are manual, see README).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
t0=$SECONDS
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"
echo "heavelab: sanitizer step passed in $((SECONDS - t0)) s" >&2

t0=$SECONDS
CXX=clang++ cmake --preset clang >/dev/null
cmake --build --preset clang -j "$jobs"
ctest --preset clang -j "$jobs"
echo "heavelab: clang build and tests passed in $((SECONDS - t0)) s" >&2

t0=$SECONDS
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target fuzz_scenario fuzz_set
corpus="$(mktemp -d)"  # new inputs go to the first directory: never the checked-in seeds
build-fuzz/tests/fuzz/fuzz_scenario -seed=1 -runs=20000 -max_len=8192 \
  "$corpus" resources/scenarios tests/fuzz/corpus/scenario 2>&1 | tail -n 1
mkdir "$corpus/set"
build-fuzz/tests/fuzz/fuzz_set -seed=1 -runs=2000 -max_len=512 \
  "$corpus/set" tests/fuzz/corpus/set 2>&1 | tail -n 1
rm -rf "$corpus"
echo "heavelab: fuzz smoke passed in $((SECONDS - t0)) s" >&2
