#!/usr/bin/env bash
# Builds SUNDIALS' CVODE with optimisation into .deps/ (run speed); run by install-deps.sh.
#
# Why: Debian 12's libsundials packages (6.4.1+dfsg1-3) are compiled without optimisation. Their
# debian/rules passes -DCMAKE_C_FLAGS=-fcommon, which replaces dpkg's CFLAGS (-O2 ...), and the
# build type is "None", so every file is built at -O0 (arguments spilled to the stack, loop
# counters in memory: see `objdump -d /usr/lib/x86_64-linux-gnu/libsundials_cvode.a`). CVODE's
# own per-step work (predictor, coefficients, error test, interpolation) is then about a third of
# a HeaveLab run. This takes the same source, Debian's source package of the installed version,
# and builds CVODE (static, position independent, no MPI) with CMake's Release flags into
# .deps/sundials-<version>/, which the CMake build prefers. The results are bit for bit those of
# the Debian library (x86-64 SSE2 arithmetic, no FMA and no reassociation at -O3): every
# preset's metrics and a J1 trajectory CSV were compared. Without network or deb-src access it
# warns and leaves the build on Debian's library (correct, slower).
set -euo pipefail
cd "$(dirname "$0")/.."
tools="$PWD/tools"
ver="$(dpkg-query -W -f='${Version}' libsundials-dev 2>/dev/null || true)"  # 6.4.1+dfsg1-3
if [ -z "$ver" ]; then
  echo "heavelab: libsundials-dev is not installed; run tools/install-deps.sh first" >&2
  exit 1
fi
prefix="$PWD/.deps/sundials-$ver"
[ -f "$prefix/.complete" ] && exit 0

warn() {
  echo "heavelab: warning: $1; the build uses Debian's SUNDIALS, which is built without" \
       "optimisation (runs ~30 % slower, same results)" >&2
  exit 0
}
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! apt-get source --download-only -qq "sundials=$ver" >/dev/null 2>&1; then
  # no deb-src entry yet: the source twins of the system's own deb entries (same archive,
  # mirror or proxy), for the suites of the installed system
  codename="$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")"
  bash "$tools/deb-src-entries.sh" "$codename" "$work/apt" ||
    warn "no deb entry for $codename in apt's sources to take a deb-src entry from"
  parts="$(eval "$(apt-config shell d Dir::Etc::sourceparts/d)" && echo "$d")"
  $SUDO rm -f "$parts"/heavelab-deb-src.*
  $SUDO cp "$work"/apt/heavelab-deb-src.* "$parts/"
  $SUDO apt-get update -qq >/dev/null 2>&1 || warn "apt-get update with deb-src failed"
  apt-get source --download-only -qq "sundials=$ver" >/dev/null 2>&1 ||
    warn "cannot download the source package sundials=$ver"
fi
tarball="$(ls ./*.orig.tar.* 2>/dev/null | head -n 1 || true)"
[ -n "$tarball" ] || warn "no orig tarball in the source package"
tar xf "$tarball"
src="$(find . -maxdepth 1 -type d -name 'sundials-*' | head -n 1)"
[ -n "$src" ] || warn "unexpected layout of the source package"
t0=$SECONDS
log="$work/log"
quiet() { "$@" >"$log" 2>&1 || { tail -n 20 "$log" >&2; return 1; }; }
quiet cmake -S "$src" -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_C_FLAGS=-fcommon -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
  -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF \
  -DBUILD_KINSOL=OFF -DBUILD_FORTRAN_MODULE_INTERFACE=OFF \
  -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF \
  -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF ||
  warn "configuring SUNDIALS failed"
quiet cmake --build build -j "$(nproc)" || warn "building SUNDIALS failed"
rm -rf "$prefix"
quiet cmake --install build || warn "installing SUNDIALS into $prefix failed"
touch "$prefix/.complete"
echo "heavelab: built an optimised CVODE ($ver) into .deps/ in $((SECONDS - t0)) s" >&2
