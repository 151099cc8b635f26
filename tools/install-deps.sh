#!/usr/bin/env bash
# Installs the Debian 12 packages HeaveLab needs (as root, apt reachable), then builds the
# optimised CVODE (tools/build-sundials.sh). Skips apt entirely when every package is installed.
#   --run   what building and running the two programs needs (tools/run.sh)
#   --test  that plus the tests, benchmarks, clang with its sanitizer and libFuzzer runtimes,
#           and the tools the tests call: packaging checks, a Slurm cluster (the default)
set -euo pipefail
mode="${1:---test}"
case "$mode" in
  --run | --test) ;;
  *) echo "usage: tools/install-deps.sh [--run | --test]" >&2; exit 2 ;;
esac
pkgs=(build-essential cmake ninja-build pkg-config
      qt6-base-dev qt6-charts-dev qt6-svg-dev libxkbcommon-dev
      libeigen3-dev libsundials-dev nlohmann-json3-dev libcli11-dev
      qt6-qpa-plugins fonts-dejavu-core)
# installed without recommends, which for clang would pull in the whole LLVM development kit
lean=()
if [ "$mode" = --test ]; then
  # pdftotext/pdfinfo/pdfimages for the report test; xvfb, xauth and parallel for the manual's
  # display-less and sharded runs; help2man (manual pages), desktop-file-utils, appstream,
  # man-db and strace for the install and package test; munge and Slurm for the cluster test
  pkgs+=(libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth parallel poppler-utils
         help2man desktop-file-utils appstream man-db strace)
  lean+=(clang libclang-rt-14-dev munge slurmctld slurmd slurm-client)
fi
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
