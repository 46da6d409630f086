#!/usr/bin/env bash
# publish_study.sh DEST TABLE.tsv COMMAND...
# publish_study.sh DEST FILE... -- COMMAND...
# — a study's tables (make cost, make damping, make protocol; with `--`
# several files, figures too) into results/<study>/ of the repository, the
# input of `make docs` (pipeline/docs.mk): DEST/FILE... and DEST/PROVENANCE
# with the command that made them (an absolute DATA=/... or BUILD=/...
# written <data>, <build>: no path of this machine), the commit, whether the work tree had
# uncommitted changes (refused unless ALLOW_DIRTY=1), the compiler, library
# versions and CPU (pipeline/environment.sh --publish), the code versions
# the tables name (a scene's, else the table's), and the CPU
# their packings took (sum of cpu_s x packings over the tables' distinct
# rows: a row is its scene, else its level, else its N, omega0 and drags, with mu and p; a
# scene in two tables counts once).  DEST is built beside itself and swapped
# in whole.
# Exit: 0 ok, 2 usage, 3 no such file, 4 refused (uncommitted changes).
set -euo pipefail
usage() { echo "usage: publish_study.sh DEST TABLE.tsv COMMAND... | DEST FILE... -- COMMAND..." >&2; exit 2; }
[ $# -ge 3 ] || usage
dest=$1
shift
files=()
if printf '%s\n' "$@" | grep -qx -- --; then
    while [ "$1" != -- ]; do files+=("$1"); shift; done
    shift
else
    files=("$1")
    shift
fi
[ ${#files[@]} -ge 1 ] && [ $# -ge 1 ] || usage
for f in "${files[@]}"; do [ -s "$f" ] || { echo "publish_study.sh: $f: missing or empty" >&2; exit 3; }; done
head=$("$(dirname "$0")/environment.sh" --publish) || exit 4
tables=()
for f in "${files[@]}"; do case $f in *.tsv) tables+=("$f") ;; esac; done
new="$dest.new.$$" old="$dest.old.$$"
trap 'rm -rf "$new" "$old"' EXIT
mkdir -p "$new"
cp -p "${files[@]}" "$new/"
cpu=$(awk -F'\t' 'FNR == 1 { h = 0 } /^#/ { next } !h { split("", c); for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    { id = ("scene" in c) ? $c["scene"] : ("level" in c) ? $c["level"] : (("N" in c) ? $c["N"] "|" $c["omega0"] "|" $c["damp_initial"] "|" $c["damp_final"] : $1)
      k = id "|" $c["mu"] "|" $c["p_target"]   # a scene of two series or tables once
      if (("cpu_s" in c) && ("n_real" in c) && $c["cpu_s"] != "nan" && !(k in seen)) {
          seen[k] = 1; s += $c["cpu_s"] * ($c["n_real"] + $c["n_dropped"]) } }
    END { if (length(seen)) printf "%.0f", s }' "${tables[@]}")
# The code versions the tables name: each scene's ("# scene X: ...
# code_version: V"), else the table's own ("# code_version: V", named by
# the table: a summary of other tables carries theirs).
code_versions() {
  local t s
  for t in "${tables[@]}"; do
    s=$(sed -n 's/^# scene \([^:]*\):.* code_version: \([^ ]*\).*/\1 \2/p' "$t")
    [ -n "$s" ] || s=$(sed -n "s/^# code_version: \([^ ]*\).*/$(basename "$t") \1/p" "$t" | sort -u)
    [ -z "$s" ] || echo "$s"
  done
}
# The command without this machine's paths: an absolute DATA=, BUILD=, ...
# reads <data>, <build>, ... (and so wherever that path recurs).
# An argument with a space is quoted (KEY='a b', 'a b'), so the line runs as written.
quote() {
  case $1 in
    *[[:space:]]*) case $1 in [A-Za-z_]*=*) printf "%s='%s'" "${1%%=*}" "${1#*=}" ;; *) printf "'%s'" "$1" ;; esac ;;
    *) printf '%s' "$1" ;;
  esac
}
command=$(for arg in "$@"; do quote "$arg"; printf ' '; done | sed 's/ $//')
for arg in "$@"; do
  case $arg in
    [A-Z]*=/*) key=${arg%%=*} dir=${arg#*=}
               command=${command//"$dir"/<$(echo "$key" | tr '[:upper:]' '[:lower:]')>} ;;
  esac
done
{
  echo "files: $(for f in "${files[@]}"; do basename "$f"; done | tr '\n' ' ' | sed 's/ $//')"
  echo "command: $command"
  echo "$head"
  echo "code versions: $(code_versions | tr '\n' ';' | sed 's/;$//')"
  if [ -n "$cpu" ]; then echo "cpu: $cpu CPU s in the packings (sum of cpu_s x packings over the tables' distinct rows)"
  else echo "cpu: not in the tables (no row with cpu_s and n_real)"; fi
} > "$new/PROVENANCE"
if [ -e "$dest" ]; then mv "$dest" "$old"; fi
mv "$new" "$dest"
echo "publish: ${files[*]} in $dest"
