#!/usr/bin/env bash
# publish_study.sh DEST TABLE.tsv COMMAND... — a study table (make cost,
# make damping) into results/<study>/ of the repository, the input of
# `make docs` (pipeline/docs.mk): DEST/TABLE and DEST/PROVENANCE with the
# command that made it, the commit (and whether src/ or pipeline/ had
# uncommitted changes), the code versions the table names, and the CPU its
# packings took (sum over distinct level/variant and point of cpu_s x
# packings).  DEST is built beside itself and swapped in whole.
# Exit: 0 ok, 2 usage, 3 no such table.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: publish_study.sh DEST TABLE.tsv COMMAND..." >&2; exit 2; }
dest=$1 table=$2
shift 2
[ -s "$table" ] || { echo "publish_study.sh: $table: missing or empty" >&2; exit 3; }
new="$dest.new.$$" old="$dest.old.$$"
trap 'rm -rf "$new" "$old"' EXIT
mkdir -p "$new"
cp -p "$table" "$new/"
dirty=$(git diff --quiet HEAD -- src pipeline 2>/dev/null || echo ' (with uncommitted changes to src/ or pipeline/)')
cpu=$(awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    { k = (("level" in c) ? $c["level"] : $1) "|" $c["mu"] "|" $c["p_target"]   # a level of two series once
      if (!(k in seen)) { seen[k] = 1; s += $c["cpu_s"] * ($c["n_real"] + $c["n_dropped"]) } }
    END { printf "%.0f", s }' "$table")
{
  echo "table: $(basename "$table")"
  echo "command: $*"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$dirty"
  echo "code versions: $(grep '^# scene ' "$table" | sed 's/^# scene \([^:]*\):.* code_version: \([^ ]*\).*/\1 \2/' | tr '\n' ';' | sed 's/;$//')"
  echo "cpu: $cpu CPU s in the packings (sum of cpu_s x packings over the table's rows)"
} > "$new/PROVENANCE"
if [ -e "$dest" ]; then mv "$dest" "$old"; fi
mv "$new" "$dest"
echo "publish: $table in $dest"
