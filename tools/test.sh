#!/usr/bin/env bash
# Fresh Debian 12 -> installed, built and the whole test suite run (model, behaviour, CLI, UI,
# the slow long-run check), then the model and CLI tests under ASan + UBSan and with clang.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
ctest --preset release -j "$(nproc)"
bash tools/sanitizers.sh
