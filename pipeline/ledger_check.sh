#!/bin/bash
# ledger_check.sh BIN LEDGER_DIR SCENE SIMULATOR RECHECK COUNT SEED MAKE...
# — `make check-results` with a results ledger: re-simulate COUNT records
# chosen at random (seed SEED) and the costliest one (jam_ledger sample)
# with this code in the data folder RECHECK (by the command MAKE..., a
# make run with the ledger off; the scene's folder there is emptied first,
# so that a sample an earlier check made is simulated again, not taken as
# up to date), and compare each with its record
# (jam_ledger check: the packing's content, steps, every statistic).  All
# the same: this code (with simulator stamp SIMULATOR) is admitted to
# append to the ledger.  Exit: 0 all the same, 1 a packing differs (the
# first one named), else that of the failing step.
set -euo pipefail
[ $# -ge 8 ] || { echo "usage: ledger_check.sh BIN LEDGER_DIR SCENE SIMULATOR RECHECK COUNT SEED MAKE..." >&2; exit 2; }
bin=$1 dir=$2 scene=$3 sim=$4 recheck=$5 count=$6 seed=$7
shift 7
mapfile -t sample < <("$bin/jam_ledger" sample "$dir" --count "$count" --seed "$seed")
[ ${#sample[@]} -gt 0 ] || { echo "check-results: $dir holds no records" >&2; exit 3; }
out=$recheck/$scene
rm -rf "$out"
echo "check-results: re-simulating ${#sample[@]} packings of $dir (seed $seed: $count at random and the costliest) in $recheck"
"$@" $(printf "$out/%s\n" "${sample[@]}" | sed 's/\.h5$/.stats.h5/')
for rel in "${sample[@]}"; do
  rc=0
  pipeline/ledger_append.sh "$bin" "$dir" "$scene" "$sim" "$out" "$out/events.jsonl" check "$rel" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "check-results: first packing that differs: $rel (this code is not admitted to append)" >&2
    exit "$rc"
  fi
done
"$bin/jam_ledger" admit "$dir" --scene "$scene" --simulator "$sim" \
  --why "check-results: ${#sample[@]} re-simulated packings (seed $seed, $count at random and the costliest) the same"
echo "check-results: ${#sample[@]} packings re-simulated, all the same as their records; this code may append to $dir"
