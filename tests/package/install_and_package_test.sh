#!/usr/bin/env bash
# The installed programs, as a user gets them: `cmake --install` into a staging /usr, then
#   - the installed heavelab-cli and heavelab run from another directory and give the build
#     tree's results (metrics byte for byte; an offscreen screenshot of the right size),
#     and under strace they open nothing in the source or build tree;
#   - desktop-file-validate and appstreamcli validate accept the desktop entry and metainfo;
#   - man -l renders both pages, and heavelab-cli's holds every subcommand and option of --help;
#   - cpack -G DEB builds heavelab_<version>_<arch>.deb whose control names the Qt runtime
#     libraries and the platform plugins, no -dev package, and whose contents are the tree;
#   - as root on a machine without heavelab installed: apt-get installs the .deb, the programs
#     run from /usr/bin, and apt-get purge leaves none of its files.
# usage: install_and_package_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"; src="$(cd "$2" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
id=org.heavelab.heavelab
stage="$work/stage"

cmake --install "$build" --prefix "$stage/usr" >"$work/install.log" || fail "cmake --install: $(tail -n 3 "$work/install.log")"
for f in bin/heavelab bin/heavelab-cli share/applications/$id.desktop share/metainfo/$id.metainfo.xml \
         share/icons/hicolor/scalable/apps/$id.svg share/icons/hicolor/48x48/apps/$id.png \
         share/icons/hicolor/256x256/apps/$id.png share/man/man1/heavelab.1.gz \
         share/man/man1/heavelab-cli.1.gz share/doc/heavelab/copyright share/doc/heavelab/README.md \
         share/doc/heavelab/model.md share/doc/heavelab/examples/slurm-study.sh \
         share/heavelab/scenarios/A3.json share/heavelab/exercises/EX1.json \
         share/heavelab/vessels/semisub.csv share/heavelab/scatter/northern-north-sea.csv; do
  [ -s "$stage/usr/$f" ] || fail "not installed: $f"
done
echo "installed $(find "$stage" -type f | wc -l) files into a staging /usr"

# the installed programs, from elsewhere, give the build tree's results
mkdir "$work/elsewhere" && cd "$work/elsewhere"
"$stage/usr/bin/heavelab-cli" run --preset A3 -q >installed.txt
"$build/app/heavelab-cli" run --preset A3 -q >built.txt
cmp installed.txt built.txt || fail "installed heavelab-cli run --preset A3 differs from the build tree's"
grep -q 'bit' installed.txt || fail "no metrics from the installed heavelab-cli"
QT_QPA_PLATFORM=offscreen "$stage/usr/bin/heavelab" --preset A3 --run-for 10 --size 1280x800 \
  --screenshot shot.png >shot.log 2>&1 || fail "installed heavelab --screenshot: $(tail -n 3 shot.log)"
size=$(od -An -tu1 -j16 -N8 shot.png | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4 "x" $5 * 16777216 + $6 * 65536 + $7 * 256 + $8}')
[ "$size" = 1280x800 ] || fail "screenshot is $size, not 1280x800"
[ "$(head -c 8 shot.png | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "screenshot is not a PNG"
if command -v strace >/dev/null; then
  strace -f -qq -e trace=%file -o trace.txt "$stage/usr/bin/heavelab-cli" run --preset A3 --t-end 5 >/dev/null
  QT_QPA_PLATFORM=offscreen strace -f -qq -e trace=%file -o trace-gui.txt \
    "$stage/usr/bin/heavelab" --preset A3 --run-for 2 --screenshot shot2.png >/dev/null 2>&1
  if grep -F -e "\"$src/" -e "\"$build/" trace.txt trace-gui.txt | grep -v -F "\"$stage/" >looked.txt; then
    fail "the installed programs look in the source or build tree: $(head -n 3 looked.txt)"
  fi
else
  echo "strace not installed: the run-time file lookups are not traced"
fi

# desktop integration files
desktop-file-validate "$stage/usr/share/applications/$id.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net "$stage/usr/share/metainfo/$id.metainfo.xml" >as.txt 2>&1 ||
  fail "appstreamcli validate: $(cat as.txt)"

# manual pages render and say what --help says
for p in heavelab heavelab-cli; do
  MANWIDTH=100 man -l "$stage/usr/share/man/man1/$p.1.gz" >"$p.man" 2>"$p.err" || fail "man -l $p: $(cat "$p.err")"
  [ ! -s "$p.err" ] || fail "man -l $p warns: $(head -n 3 "$p.err")"
  grep -q "^NAME" "$p.man" || fail "$p(1) has no NAME section"
done
subs=$("$stage/usr/bin/heavelab-cli" --help | sed -n '/^Subcommands:/,/^$/p' | awk '/^  [a-z]/ {print $1}')
[ -n "$subs" ] || fail "heavelab-cli --help lists no subcommands"
for s in $subs; do
  grep -q "heavelab-cli $s" heavelab-cli.man || fail "heavelab-cli(1) has no section for $s"
  for o in $("$stage/usr/bin/heavelab-cli" "$s" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
    grep -q -- "$o" heavelab-cli.man || fail "heavelab-cli(1) lacks $s $o"
  done
done
for o in $("$stage/usr/bin/heavelab" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u); do
  grep -q -- "$o" heavelab.man || fail "heavelab(1) lacks $o"
done
echo "manual pages: $(echo "$subs" | wc -w) subcommands, every option of --help"

# the Debian package
(cd "$build" && cpack --config CPackConfig.cmake -G DEB) >"$work/cpack.log" 2>&1 || fail "cpack: $(tail -n 5 "$work/cpack.log")"
deb=$(ls "$build"/package/heavelab_*_*.deb)
dpkg-deb --info "$deb" >info.txt
depends=$(sed -n 's/^ Depends: //p' info.txt)
names=$(tr ',' '\n' <<<"$depends" | awk '{print $1}')
for lib in libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6svg6 qt6-qpa-plugins libc6 libstdc++6; do
  grep -q -x -F "$lib" <<<"$names" || fail "Depends lacks $lib: $depends"
done
! grep -q -- '-dev' <<<"$depends" || fail "Depends names a -dev package: $depends"
dpkg-deb --contents "$deb" | awk '{print $6}' | sed 's|^\./|/|; s|/$||' | sort >contents.txt
(cd "$stage" && find . -mindepth 1 | sed 's|^\.||' | sort) >staged.txt
comm -3 contents.txt staged.txt | grep -v -E '^\s*/?$' >diff.txt || true
[ ! -s diff.txt ] || fail ".deb contents differ from the install tree: $(head -n 5 diff.txt)"
echo "package $(basename "$deb"): $(du -k "$deb" | cut -f1) kB, Depends: $depends"

# install and remove it for real (root, heavelab not installed: a throwaway machine such as CI)
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null && ! dpkg-query -W heavelab >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$deb" >apt.log 2>&1 ||
    fail "apt-get install: $(tail -n 5 apt.log)"
  /usr/bin/heavelab-cli run --preset A3 -q >system.txt || { apt-get purge -y -qq heavelab >/dev/null 2>&1; fail "installed /usr/bin/heavelab-cli"; }
  cmp system.txt built.txt || { apt-get purge -y -qq heavelab >/dev/null 2>&1; fail "/usr/bin/heavelab-cli differs"; }
  man -w heavelab-cli >/dev/null || { apt-get purge -y -qq heavelab >/dev/null 2>&1; fail "man heavelab-cli not found"; }
  dpkg -L heavelab | sort >listed.txt
  DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq heavelab >>apt.log 2>&1 || fail "apt-get purge: $(tail -n 5 apt.log)"
  left=$(while read -r f; do if [ -f "$f" ]; then echo "$f"; fi; done <listed.txt)
  [ -z "$left" ] || fail "files left after purge: $left"
  ! dpkg-query -W heavelab >/dev/null 2>&1 || fail "heavelab still registered after purge"
  echo "apt-get installed and purged the package cleanly"
else
  echo "not root, or heavelab already installed: the system install and removal is not tried"
fi
echo PASS
