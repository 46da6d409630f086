#!/usr/bin/env bash
# bench_states.sh — the bench states live in the repository and are what
# `make bench` and the tests say: every conf_N*.txt has its .vel, the LAMMPS
# data file that conf_to_lmp.sh makes from them has the checksum of the
# generator's own file (tests/bench/states/lmp.sha256), our reader takes
# each state with N grains, and conf_to_lmp.sh refuses a short .vel.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
SIM=$BUILD/bin/jam_simulate
STATES=tests/bench/states
scratch bench_states

for N in 256 1000 4000; do
  conf=$STATES/conf_N$N.txt vel=$STATES/conf_N$N.vel
  check "N = $N: state and velocities present" '[ -r "$conf" ] && [ -r "$vel" ]'
  bash tests/bench/conf_to_lmp.sh "$conf" "$vel" > "$root/conf_N$N.lmp"
  check "N = $N: conf_to_lmp.sh exits 0" '[ $? -eq 0 ]'
  (cd "$root" && grep " conf_N$N.lmp\$" "$OLDPWD/$STATES/lmp.sha256" | sha256sum -c --quiet -) > "$root/sum.out" 2>&1
  check "N = $N: the .lmp has the generator's bytes" '[ $? -eq 0 ] || { cat "$root/sum.out"; false; }'
  "$SIM" --scene tests/bench/bench.scene --from "$conf" --vel "$vel" --evaluate -o "$root/ev$N.h5" --quiet
  check "N = $N: jam_simulate --evaluate reads it" '[ $? -eq 0 ] && [ -s "$root/ev$N.h5" ]'
  [ -s "$root/ev$N.h5" ] && rm -f "$root/ev$N.h5"
done
head -n 100 "$STATES/conf_N256.vel" > "$root/short.vel"
bash tests/bench/conf_to_lmp.sh "$STATES/conf_N256.txt" "$root/short.vel" > /dev/null 2> "$root/err"
check "conf_to_lmp.sh: too few velocities is exit 3, named" '[ $? -eq 3 ] && grep -q "velocities for 256 grains" "$root/err"'

finish bench_states
