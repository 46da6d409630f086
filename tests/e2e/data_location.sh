#!/usr/bin/env bash
# data_location.sh — where the data folder lies does not change a byte:
# one point of the tiny scene (2 packings, their statistics, the point's
# tables) made by `make DATA=...` in two folders, one deeper and reached
# through a symlink, gives identical rNN.h5, rNN.stats.h5, rNN.stats.tsv,
# point.tsv, cm.tsv and scatter.tsv; so do the scene tables jam_tsvcat makes
# from them, a --from run and jam_packing_tsv's tables.  Inputs are recorded
# relative to the output's folder (FORMATS.md), which is checked too.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
BIN=$BUILD/bin
scratch data_location
PT=tiny/points/mu_0.1/p_1e-3
mkdir -p "$root/deep/er/b"
ln -s "$root/deep/er/b" "$root/link"
for d in "$root/a" "$root/link"; do
  mk SCENE=tiny DATA="$d" "$d/$PT/point.tsv" > "$root/make.log" 2>&1
  check "make DATA=$d one point: exit 0" '[ $? -eq 0 ] || { tail -5 "$root/make.log"; false; }'
  # the pipeline's next steps and two tools that record an input, by hand
  "$BIN/jam_tsvcat" -o "$d/tiny/points.tsv" "$d/$PT/point.tsv" &&
    "$BIN/jam_tsvcat" -o "$d/tiny/realizations.tsv" "$d/$PT/r00.stats.tsv" "$d/$PT/r01.stats.tsv" &&
    "$BIN/jam_simulate" --scene pipeline/scenes/tiny.scene --from "$d/$PT/r00.h5" --evaluate \
      -o "$d/$PT/eval.h5" --quiet &&
    "$BIN/jam_packing_tsv" "$d/$PT/r00.h5" --disks "$d/$PT/r00.disks.tsv" --contacts "$d/$PT/r00.contacts.tsv"
  check "tables, --from and packing tables under $d: exit 0" '[ $? -eq 0 ]'
done

for f in $PT/r00.h5 $PT/r01.h5 $PT/r00.stats.h5 $PT/r01.stats.h5 $PT/r00.stats.tsv \
         $PT/r01.stats.tsv $PT/point.tsv $PT/cm.tsv $PT/scatter.tsv tiny/points.tsv \
         tiny/realizations.tsv $PT/eval.h5 $PT/r00.disks.tsv $PT/r00.contacts.tsv; do
  check "$f: same bytes under both data folders" \
    '[ -s "$root/a/$f" ] && cmp "$root/a/$f" "$root/link/$f"'
done

# what they record instead of the folder
check "stats .h5 names its packing as r00.h5" \
  'h5dump -a /input "$root/a/$PT/r00.stats.h5" | grep -q "(0): \"r00.h5\""'
check "stats .tsv names its packing as r00.h5" 'grep -qx "# inputs: r00.h5" "$root/a/$PT/r00.stats.tsv"'
check "point.tsv names its inputs as rNN.stats.h5" \
  '[ "$(grep "^# inputs:" "$root/a/$PT/point.tsv")" = "$(printf "# inputs: r00.stats.h5\n# inputs: r01.stats.h5")" ]'
check "points.tsv names its input relative to the scene folder" \
  'grep -qx "# inputs: points/mu_0.1/p_1e-3/point.tsv" "$root/a/tiny/points.tsv"'
check "a --from packing names its source as r00.h5" \
  'h5dump -a /parameters/source "$root/a/$PT/eval.h5" | grep -q "(0): \"r00.h5\""'
check "no output mentions either folder" \
  '! grep -rlF -e "$root/" "$root/a" "$root/deep" --exclude=events.jsonl'

finish data_location
