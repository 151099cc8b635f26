#!/usr/bin/env bash
# Fresh Debian 12 -> installed, built and HeaveLab started: the desktop simulator when a display
# is available, otherwise the headless A3 run printing its metrics (spec 12.3, JSON).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x build/app/heavelab ]; then
  exec build/app/heavelab "$@"
fi
echo "heavelab: no display; running preset A3 headless (heavelab-cli run --preset A3)" >&2
exec build/app/heavelab-cli run --preset A3 "$@"
