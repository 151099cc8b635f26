#!/usr/bin/env bash
# Installs the Debian 12 packages HeaveLab needs to build, test and run (as root, apt reachable).
# Skips apt entirely when every package is already installed.
set -euo pipefail
pkgs=(build-essential cmake ninja-build pkg-config
      qt6-base-dev qt6-charts-dev qt6-svg-dev libxkbcommon-dev
      libeigen3-dev libsundials-dev nlohmann-json3-dev libcli11-dev
      libgtest-dev libgmock-dev libbenchmark-dev
      qt6-qpa-plugins fonts-dejavu-core xvfb xauth parallel poppler-utils)
# clang build check (tools/sanitizers.sh) and libFuzzer + clang's sanitizer runtimes (preset
# fuzz); without recommends, which would pull in the whole LLVM development kit
lean=(clang libclang-rt-14-dev)
missing=(); missingLean=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
for p in "${lean[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missingLean+=("$p")
done
if ((${#missing[@]} + ${#missingLean[@]})); then
  echo "heavelab: installing ${missing[*]} ${missingLean[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  if ((${#missing[@]})); then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
  if ((${#missingLean[@]})); then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
      "${missingLean[@]}" >/dev/null
  fi
fi
bash "$(dirname "$0")/build-sundials.sh"
