#!/usr/bin/env bash
# corruption.sh [TABLE.tsv] — every payload byte is checked: a packing, a
# statistics file and a checkpoint of the tiny scene each get FLIPS random
# single-byte changes (seeded: the same offsets and values every run), one
# at a time, and their reader reads each copy: jam_packing_content (a
# packing), jam_aggregate (statistics), jam_simulate resuming a --from run
# (a checkpoint).  A copy must never crash its reader (a signal or a hang)
# and never be read with exit 0 into another value than the clean file's
# (the reader's text output, or the resumed packing's content, compared);
# every refusal names the file.  The counts per file type (refused, exit 0
# with the same value, exit 0 with a changed value, crashed) are printed as
# a table, and written to TABLE.tsv when given (results/corruption/, rendered
# into docs/ROBUSTNESS.md by pipeline/corruption_docs.sh).
# FLIPS (default 200) and SEED (default 24) set the trials.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
table_out=${1:-}
FLIPS=${FLIPS:-200} SEED=${SEED:-24}
BIN=$(cd "$BUILD/bin" && pwd)
TINY=$(pwd)/pipeline/scenes/tiny.scene
for t in jam_simulate jam_extract jam_aggregate jam_packing_content; do
  [ -x "$BIN/$t" ] || { echo "FAIL - $BIN/$t not built"; exit 1; }
done
scratch corruption
cd "$root"

# ---- the clean files ----
"$BIN/jam_simulate" --scene "$TINY" --mu 0.1 --p 1e-3 --realization 0 --quiet -o packing.h5
check "clean packing made" '[ $? -eq 0 ] && [ -s packing.h5 ]'
"$BIN/jam_extract" packing.h5 -o stats.h5 2> /dev/null
check "clean statistics made" '[ $? -eq 0 ] && [ -s stats.h5 ]'
# A checkpoint at a known step: a --from run checkpoints every 100 steps and
# cannot write its output (no such folder), so its last checkpoint stays.
printf 'n = 64\ncheckpoint_every = 100\n' > ck.scene
"$BIN/jam_simulate" --scene ck.scene --from packing.h5 --mu 0.1 --steps 300 --quiet \
    --checkpoint checkpoint.h5 -o no/such/folder.h5 2> /dev/null
check "clean checkpoint made (step 300)" '[ -s checkpoint.h5 ]'

# read TYPE FILE OUT: the reader of TYPE on FILE, its text on OUT; its exit code
read_file() {
  case $1 in
    packing) timeout 20 "$BIN/jam_packing_content" "$2" > "$3" 2> err ;;
    stats) timeout 20 "$BIN/jam_aggregate" -b 50 -o point.tsv --cm cm.tsv --scatter sc.tsv \
             "$2" > /dev/null 2> err && cat point.tsv cm.tsv sc.tsv > "$3" ;;
    checkpoint)
      # the resume consumes (removes) its checkpoint: it reads a copy
      cp "$2" resume.h5
      timeout 20 "$BIN/jam_simulate" --scene ck.scene --from packing.h5 --mu 0.1 --steps 50 \
          --quiet --checkpoint resume.h5 -o resumed.h5 2> err &&
        "$BIN/jam_packing_content" resumed.h5 > "$3"
      local rc=$?
      sed -i "s|resume\.h5|$2|g" err   # name the file read as the one tried
      rm -f resume.h5 resumed.h5
      return $rc ;;
  esac
}

# flip FILE OFFSET XOR: byte OFFSET of FILE (a copy of the clean file,
# whose bytes are in $bytes) becomes itself XOR (1..255)
flip() {
  # shellcheck disable=SC2059  # the format is the byte itself
  printf "$(printf '\\%03o' $((bytes[$2] ^ $3)))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}

rows=()
for type in packing stats checkpoint; do
  clean=$type.h5
  mkdir -p trial
  cp "$clean" trial/$type.h5
  read_file $type trial/$type.h5 want.txt
  check "$type: the clean file reads (exit 0)" '[ $? -eq 0 ] && [ -s want.txt ]'
  size=$(stat -c %s "$clean")
  read -r -a bytes <<< "$(od -An -v -tu1 "$clean" | tr -s ' \n' '  ')"
  refused=0 same=0 changed=0 crashed=0 unnamed=0 first_changed="" first_crash=""
  while read -r off xor; do
    cp "$clean" trial/$type.h5
    flip trial/$type.h5 "$off" "$xor"
    read_file $type trial/$type.h5 got.txt
    rc=$?
    if [ $rc -ge 124 ]; then
      crashed=$((crashed + 1)); [ -n "$first_crash" ] || first_crash="byte $off ^ $xor: exit $rc"
    elif [ $rc -ne 0 ]; then
      refused=$((refused + 1))
      grep -qF "trial/$type.h5" err || unnamed=$((unnamed + 1))
    elif cmp -s want.txt got.txt; then
      same=$((same + 1))
    else
      changed=$((changed + 1)); [ -n "$first_changed" ] || first_changed="byte $off ^ $xor"
    fi
  done < <(awk -v n="$FLIPS" -v size="$size" -v seed="$SEED" \
               'BEGIN { srand(seed); for (i = 0; i < n; i++)
                        printf "%d %d\n", int(rand() * size), 1 + int(rand() * 255) }')
  echo "$type: $FLIPS flips of $size bytes: $refused refused, $same exit 0 same value," \
       "$changed exit 0 changed value, $crashed crashed"
  check "$type: no flip crashes its reader${first_crash:+ (first: $first_crash)}" '[ $crashed -eq 0 ]'
  check "$type: no flip is read as a changed value${first_changed:+ (first: $first_changed)}" \
    '[ $changed -eq 0 ]'
  check "$type: every refusal names the file ($unnamed do not)" '[ $unnamed -eq 0 ]'
  check "$type: most flips are refused (the payload is checked)" '[ $((refused * 2)) -gt "$FLIPS" ]'
  rows+=("$(printf '%s\t%s\t%d\t%d\t%d\t%d\t%d\t%d' $type \
    "$(case $type in packing) echo jam_packing_content ;; stats) echo jam_aggregate ;;
                     checkpoint) echo jam_simulate ;; esac)" \
    "$size" "$FLIPS" $refused $same $changed $crashed)")
done

if [ -n "$table_out" ]; then
  cd - > /dev/null
  {
    echo "# tool: tests/e2e/corruption.sh (bash tests/e2e/corruption.sh TABLE.tsv)"
    echo "# code_version: $(cat "$BUILD/code_version.txt" 2>/dev/null || "$BIN/jam_packing_content" --meta code_version "$root/packing.h5")"
    echo "# files: the tiny scene's packing at mu = 0.1, p = 1e-3, realization 0, its jam_extract statistics, and a checkpoint of a --from run at step 300"
    echo "# trials: $FLIPS single-byte changes per file, one at a time: byte at a uniform random offset XOR a random 1..255 (awk srand($SEED))"
    echo "# type: the file type; reader: the tool that reads it"
    echo "# bytes: the clean file's size; flips: the trials"
    echo "# refused: the reader exits non-zero naming the file"
    echo "# same: exit 0, its output the clean file's (a byte no value depends on)"
    echo "# changed: exit 0 with another output than the clean file's (a corruption read as data)"
    echo "# crashed: a signal or a hang (20 s)"
    printf 'type\treader\tbytes\tflips\trefused\tsame\tchanged\tcrashed\n'
    printf '%s\n' "${rows[@]}"
  } > "$table_out.tmp.$$" && mv "$table_out.tmp.$$" "$table_out"
  echo "table: $table_out"
fi
finish corruption
