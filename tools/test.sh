#!/usr/bin/env bash
# CI (.ci/run): fresh Debian 12 -> test dependencies installed, then two builds, each stage timed:
#   release (gcc): everything but the benchmarks and performance probes; every ctest label
#     (unit, behaviour, cli, ui, slow; cluster and package beside the sanitizer build)
#   sanitize (clang, ASan + UBSan + libFuzzer instrumentation, no GUI): tools/sanitizers.sh, which
#     also runs the release build's CLI tests against the instrumented heavelab-cli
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
timed "release tests" ctest --preset release -j "$jobs" -LE 'cluster|package'
# the Slurm cluster and package tests wait on daemons, dpkg and apt more than they compute: they
# run beside the sanitizer build
side="$(mktemp -d)"
( t0=$SECONDS
  ctest --preset release -L 'cluster|package' >"$side/log" 2>&1
  echo "$? $((SECONDS - t0))" >"$side/rc" ) &
bash tools/sanitizers.sh
wait
cat "$side/log"
read -r rc secs <"$side/rc"
[ "$rc" -eq 0 ] || { echo "heavelab: cluster and package tests failed" >&2; exit 1; }
echo "heavelab: cluster and package tests passed in $secs s (beside the sanitizer stages)" >&2
