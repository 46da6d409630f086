#!/usr/bin/env bash
# bench_states.sh — the bench states live in the repository and are what
# `make bench` and the tests say: every conf_N*.txt has its .vel, the LAMMPS
# data file that conf_to_lmp.sh makes from them has the checksum of the
# generator's own file (tests/bench/states/lmp.sha256), our reader takes
# each state with N grains, and conf_to_lmp.sh refuses a short .vel; the
# bench without LAMMPS says so and how to install it, and gives no ratio
# (a run of 100 steps at N = 256: the numbers are not what is tested).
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

# the bench with no lmp on PATH
nolmp=$(tr ':' '\n' <<< "$PATH" | while read -r d; do [ -x "$d/lmp" ] || printf '%s:' "$d"; done)
PATH=${nolmp%:} SIZES=256 MUS=0 PSTEPS=25600 REPEATS=1 CONV_POINTS= BENCH_CPU=0 \
  BENCH_RESULTS=$root/bench.txt bash tests/bench/run.sh > "$root/bench.out" 2>&1
check "bench without LAMMPS: exit 0" '[ $? -eq 0 ] || { tail -5 "$root/bench.out"; false; }'
check "...says lammps: none and how to install it" \
  'grep -qF "lammps: none (WITH_LAMMPS=1 bash pipeline/install-deps.sh installs it)" "$root/bench.out"'
check "...and no LAMMPS column or ratio" \
  '! grep -q "lammps_ns\|lammps/ours" "$root/bench.out" && grep -qx "# N	mu	steps	dt_ours	ours_ns" "$root/bench.out" &&
   awk -F"\t" "/^256\t/ { n++; if (NF != 5) bad++ } END { exit !(n == 1 && !bad) }" "$root/bench.out"'
check "...the table in BENCH_RESULTS" 'cmp -s <(grep -v "^# written" "$root/bench.out") "$root/bench.txt"'

finish bench_states
