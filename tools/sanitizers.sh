#!/usr/bin/env bash
# CI stage: one clang build (preset sanitize -> build-sanitize/) of the model, the CLI and the
# model tests, instrumented for libFuzzer and checked by AddressSanitizer (leak detection on) and
# UBSan. It runs the model tests (label unit) and the CLI's smoke and docs tests in that build,
# then the release build's CLI tests (build/, label cli) against the instrumented heavelab-cli
# (test preset sanitize-cli): those tests only start the CLI and read its output, so the
# process worth checking is the CLI, and the tests need not be compiled a second time (their
# few in-process calls, the --f parser and the model's frequency response, run uninstrumented
# there; both also run instrumented, through the CLI and in the model tests). Then a short
# deterministic libFuzzer run of both fuzz targets (the long runs are manual, see
# docs/building.md). No GUI: UI tests and their timing assertions are never run under
# sanitizers. Each stage prints its time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
timed() {  # timed <stage> <command...>: runs it, then prints how long it took
  local stage="$1" t0=$SECONDS
  shift
  "$@"
  echo "heavelab: $stage passed in $((SECONDS - t0)) s" >&2
}
fuzzSmoke() {
  local corpus
  corpus="$(mktemp -d)"  # new inputs go to the first directory: never the checked-in seeds
  mkdir "$corpus/scenario" "$corpus/set"
  build-sanitize/tests/fuzz/fuzz_scenario -seed=1 -runs=20000 -max_len=8192 \
    "$corpus/scenario" resources/scenarios tests/fuzz/corpus/scenario 2>&1 | tail -n 1
  build-sanitize/tests/fuzz/fuzz_set -seed=1 -runs=2000 -max_len=512 \
    "$corpus/set" tests/fuzz/corpus/set 2>&1 | tail -n 1
  rm -rf "$corpus"
}
cmake --preset sanitize >/dev/null
# only what runs here: the model tests, the CLI, the fuzz targets
timed "sanitize build" cmake --build --preset sanitize -j "$jobs" --target heavelab_model_tests \
  heavelab-cli fuzz_scenario fuzz_set
timed "sanitize tests" ctest --preset sanitize -j "$jobs"
# the CLI tests of the release build: in CI tools/test.sh built them (and the package test may
# be running in build/ beside this); run alone, this builds them
if [ ! -x build/tests/cli/heavelab_cli_tests ]; then
  [ -f build/build.ninja ] || cmake --preset release -DHEAVELAB_BUILD_BENCHMARKS=OFF >/dev/null
  timed "release CLI tests build" cmake --build --preset release -j "$jobs" \
    --target heavelab_cli_tests
fi
timed "sanitize CLI tests" ctest --preset sanitize-cli -j "$jobs"
timed "fuzz smoke" fuzzSmoke
