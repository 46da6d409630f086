#!/bin/bash
# publish_results.sh DEST OUT FILE... — copy a scene's results FILE (paths
# relative to OUT) into DEST (results/<scene>/ of the repository), keeping
# their relative paths.  DEST is built beside itself and then swapped in, so
# an interrupted publish leaves the old results whole.  A file PROVENANCE
# names the commit, the code version of the tables and packings, and the
# event logs the cost prediction came from ($PLAN_LOGS, relative to DATA);
# $SCENE and $REALIZATIONS name the scene and how many of its realizations
# the tables hold; the environment (compiler, libraries, CPU) and whether
# the work tree had uncommitted changes, which refuses the publish unless
# ALLOW_DIRTY=1 (pipeline/environment.sh --publish).
# Exit: 0 ok, 2 usage, 4 refused (uncommitted changes).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: publish_results.sh DEST OUT FILE..." >&2; exit 2; }
dest=$1 out=$2
shift 2
head=$("$(dirname "$0")/environment.sh" --publish) || exit 4
new="$dest.new.$$" old="$dest.old.$$"
trap 'rm -rf "$new" "$old"' EXIT
mkdir -p "$new"
for rel in "$@"; do
  mkdir -p "$new/$(dirname "$rel")"
  cp -p "$out/$rel" "$new/$rel"
done
{
  echo "scene: ${SCENE:-$(basename "$out")}, ${REALIZATIONS:-all} realizations per point"
  echo "$head"
  echo "tables: $(grep -m1 '^# code_version:' "$out/points.tsv" | cut -d' ' -f3-)"
  echo "cost predicted from: ${PLAN_LOGS:-unknown}"
  echo "packings: $(grep -v '^#' "$out/packings.sha256" | wc -l), code versions: $(grep -v '^#' "$out/packings.sha256" | cut -f3 | sort -u | tr '\n' ' ')"
} > "$new/PROVENANCE"
# The results ledger (FORMATS.md 10) lives in DEST and is not remade by a
# publish: it goes over with the rest (a copy: an interrupted publish
# leaves the old one whole).
if [ -d "$dest/ledger" ]; then cp -a "$dest/ledger" "$new/ledger"; fi
if [ -e "$dest" ]; then mv "$dest" "$old"; fi
mv "$new" "$dest"
echo "publish: $# files of $out in $dest"
