#!/usr/bin/env bash
# Writes deb-src entries for the installed system's Debian suites into a directory (for
# tools/build-sundials.sh): a copy of every enabled `deb` entry of apt's own sources whose suite
# is <codename> or <codename>-updates, with the same archive (URIs), components and options
# (Signed-By, Architectures, ...), so a mirror or proxy configured there is the one used.
# Both formats: one-line entries (sources.list, *.list) go to heavelab-deb-src.list, deb822
# stanzas (*.sources) to heavelab-deb-src.sources. Which files apt reads comes from apt-config
# (Dir::Etc::sourcelist, Dir::Etc::sourceparts). Exit status 1 when there was no entry to copy.
#   tools/deb-src-entries.sh <codename> <output directory>
set -euo pipefail
codename="$1"
out="$2"
eval "$(apt-config shell list Dir::Etc::sourcelist/f parts Dir::Etc::sourceparts/d)"
lists=(); sources=()
[ -f "$list" ] && lists+=("$list")
for f in "$parts"/*.list; do
  [ -f "$f" ] && [ "${f##*/}" != heavelab-deb-src.list ] && lists+=("$f")
done
for f in "$parts"/*.sources; do
  [ -f "$f" ] && [ "${f##*/}" != heavelab-deb-src.sources ] && sources+=("$f")
done

# one-line: deb [options] uri suite component...
oneLine() {
  awk -v a="$codename" -v b="$codename-updates" '
    { sub(/#.*/, "") }
    $1 != "deb" { next }
    {
      rest = substr($0, index($0, "deb") + 3)
      opts = ""
      if (match(rest, /^[ \t]*\[[^]]*\]/)) {
        opts = substr(rest, RSTART, RLENGTH)
        sub(/^[ \t]+/, "", opts)
        rest = substr(rest, RSTART + RLENGTH)
      }
      n = split(rest, f, /[ \t]+/)
      k = 0
      for (i = 1; i <= n; i++) if (f[i] != "") w[++k] = f[i]
      if (k >= 3 && (w[2] == a || w[2] == b)) {
        line = "deb-src" (opts == "" ? "" : " " opts) " " w[1] " " w[2]
        for (i = 3; i <= k; i++) line = line " " w[i]
        print line
      }
      delete w
    }' "$@"
}

# deb822: stanzas separated by blank lines; a field may go on over lines that start with a
# space (an inline Signed-By key). Types becomes deb-src, Suites keeps the matching suites.
deb822() {
  awk -v a="$codename" -v b="$codename-updates" '
    function flush(   i, n, s, kept, out) {
      if (nf && hasDeb && !hasSrc && !disabled) {
        n = split(suites, s, /[ \t]+/)
        kept = ""
        for (i = 1; i <= n; i++) if (s[i] == a || s[i] == b) kept = kept " " s[i]
        if (kept != "") {
          out = "Types: deb-src\nSuites:" kept "\n"
          for (i = 1; i <= nf; i++) out = out field[i] "\n"
          printf "%s%s", (printed++ ? "\n" : ""), out
        }
      }
      nf = 0; hasDeb = 0; hasSrc = 0; disabled = 0; suites = ""; cur = ""
    }
    /^[ \t]*#/ { next }
    /^[ \t]*$/ { flush(); next }
    /^[ \t]/ { if (cur == "keep") field[nf] = field[nf] "\n" $0; next }
    {
      name = tolower(substr($0, 1, index($0, ":") - 1))
      value = substr($0, index($0, ":") + 1)
      cur = "drop"
      if (name == "types") {
        hasDeb = (" " value " ") ~ /[ \t]deb[ \t]/
        hasSrc = (" " value " ") ~ /[ \t]deb-src[ \t]/
      } else if (name == "suites") {
        suites = value
      } else if (name == "enabled") {
        disabled = value ~ /[Nn][Oo]/
      } else {
        field[++nf] = $0
        cur = "keep"
      }
    }
    END { flush() }' "$@"
}

found=1
mkdir -p "$out"
if ((${#lists[@]})); then
  text="$(oneLine "${lists[@]}")"
  [ -n "$text" ] && printf '%s\n' "$text" >"$out/heavelab-deb-src.list" && found=0
fi
if ((${#sources[@]})); then
  text="$(for f in "${sources[@]}"; do deb822 "$f"; echo; done)"
  text="$(printf '%s\n' "$text" | cat -s)"
  text="${text#$'\n'}"
  [ -n "$text" ] && printf '%s\n' "$text" >"$out/heavelab-deb-src.sources" && found=0
fi
exit "$found"
