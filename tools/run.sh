#!/usr/bin/env bash
# Fresh Debian 12 -> installed, built and HeaveLab started: the desktop simulator when a display
# is available, otherwise the headless A3 run printing its metrics (JSON). Installs and builds
# only what running needs: the two programs, no tests, no benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh --run
cmake --preset release -DHEAVELAB_BUILD_TESTS=OFF -DHEAVELAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build --preset release -j "$(nproc)" --target heavelab heavelab-cli
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/heavelab "$@"
fi
echo "heavelab: no display; running preset A3 headless (heavelab-cli run --preset A3)" >&2
exec build/app/heavelab-cli run --preset A3 "$@"
