#!/usr/bin/env bash
# CI (.ci/run): fresh Debian 12 -> test dependencies installed, then two builds, each stage timed:
#   release (gcc): everything but the benchmarks and performance probes; every ctest label
#     (unit, behaviour, cli, ui, slow)
#   sanitize (clang, ASan + UBSan + libFuzzer instrumentation, no GUI): tools/sanitizers.sh
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
timed() {  # timed <stage> <command...>: runs it, then prints how long it took
  local stage="$1" t0=$SECONDS
  shift
  "$@"
  echo "heavelab: $stage passed in $((SECONDS - t0)) s" >&2
}
timed "dependencies" bash tools/install-deps.sh --test
cmake --preset release -DHEAVELAB_BUILD_BENCHMARKS=OFF >/dev/null
timed "release build" cmake --build --preset release -j "$jobs"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
timed "release tests" ctest --preset release -j "$jobs"
bash tools/sanitizers.sh
