#!/usr/bin/env bash
# CI stage: one clang build (preset sanitize -> build-sanitize/) of the model, the CLI and their
# tests, instrumented for libFuzzer and checked by AddressSanitizer (leak detection on) and
# UBSan. It runs the model and CLI tests (labels unit and cli; no GUI: UI tests and their timing
# assertions are never run under sanitizers), then a short deterministic libFuzzer run of both
# fuzz targets (the long runs are manual, see docs/building.md). Each stage prints its time.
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
# only what runs here: the model and CLI tests, the CLI they call, the fuzz targets
timed "sanitize build" cmake --build --preset sanitize -j "$jobs" --target heavelab_model_tests \
  heavelab_cli_tests heavelab-cli fuzz_scenario fuzz_set
timed "sanitize tests" ctest --preset sanitize -j "$jobs"
timed "fuzz smoke" fuzzSmoke
