#!/usr/bin/env bash
# corruption.sh [TABLE.tsv] — every payload byte is checked: a packing, a
# statistics file and a checkpoint of the tiny scene each get FLIPS random
# single-byte changes (seeded: the same offsets and values every run), one
# at a time (the same bytes on every machine), and their reader reads each copy: jam_packing_content (a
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
    checkpoint)   # (a resume that succeeds removes its checkpoint: FILE is a copy)
      timeout 20 "$BIN/jam_simulate" --scene ck.scene --from packing.h5 --mu 0.1 --steps 50 \
          --quiet --checkpoint "$2" -o resumed.h5 2> err &&
        "$BIN/jam_packing_content" resumed.h5 > "$3"
      local rc=$?
      rm -f resumed.h5
      return $rc ;;
  esac
}

# The corrupt copies, made in one process (a fork or two per copy would be
# most of the test's time): flipcopies CLEAN DIR N SEED writes DIR/K.h5
# (K = 0..N-1), CLEAN with byte OFFSET XOR X (1..255), and prints "K OFFSET
# X" per copy; offsets and values from xorshift64 seeded by SEED, so every
# machine tries the same bytes.
cat > flipcopies.c <<'C'
#include <stdio.h>
#include <stdlib.h>
static unsigned long long s;
static unsigned long long next(void) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; }
int main(int argc, char **argv)
{
    if (argc != 5) return 2;
    FILE *f = fopen(argv[1], "rb");
    if (!f) return 1;
    static unsigned char b[1 << 22];
    size_t n = fread(b, 1, sizeof b, f);
    fclose(f);
    s = 0x9e3779b97f4a7c15ULL ^ strtoull(argv[4], NULL, 10);
    for (long k = 0; k < atol(argv[3]); k++) {
        size_t off = (size_t)(next() % n);
        unsigned x = 1 + (unsigned)(next() % 255);
        char name[4096];
        snprintf(name, sizeof name, "%s/%ld.h5", argv[2], k);
        b[off] ^= (unsigned char)x;
        FILE *g = fopen(name, "wb");
        if (!g || fwrite(b, 1, n, g) != n || fclose(g) != 0) return 1;
        b[off] ^= (unsigned char)x;
        printf("%ld %zu %u\n", k, off, x);
    }
    return 0;
}
C
cc -O1 -o flipcopies flipcopies.c || { echo "FAIL - the copy maker does not build"; exit 1; }

rows=()
for type in packing stats checkpoint; do
  clean=$type.h5
  mkdir -p trial
  cp "$clean" trial/$type.h5
  read_file $type trial/$type.h5 want.txt
  check "$type: the clean file reads (exit 0)" '[ $? -eq 0 ] && [ -s want.txt ]'
  size=$(stat -c %s "$clean")
  rm -rf copies && mkdir copies
  ./flipcopies "$clean" copies "$FLIPS" "$SEED" > offsets.txt
  check "$type: $FLIPS corrupt copies made" '[ $? -eq 0 ] && [ "$(wc -l < offsets.txt)" -eq "$FLIPS" ]'
  want=$(< want.txt)
  refused=0 same=0 changed=0 crashed=0 unnamed=0 first_changed="" first_crash=""
  while read -r k off xor; do
    mv copies/$k.h5 trial/$type.h5
    read_file $type trial/$type.h5 got.txt
    rc=$?
    if [ $rc -ge 124 ]; then
      crashed=$((crashed + 1)); [ -n "$first_crash" ] || first_crash="byte $off ^ $xor: exit $rc"
    elif [ $rc -ne 0 ]; then
      refused=$((refused + 1))
      [[ $(< err) == *"trial/$type.h5"* ]] || unnamed=$((unnamed + 1))
    elif [ "$(< got.txt)" = "$want" ]; then
      same=$((same + 1))
    else
      changed=$((changed + 1)); [ -n "$first_changed" ] || first_changed="byte $off ^ $xor"
    fi
  done < offsets.txt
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
    echo "# trials: $FLIPS single-byte changes per file, one at a time: the byte at a random offset XOR a random 1..255 (xorshift64, seed $SEED)"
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
