#!/usr/bin/env bash
# pipeline.sh — the Make graph end to end on the tiny scene:
# every figure exists; a second run does nothing; `make point` touches only
# that point and what depends on it; -j1 and -j2 give identical bytes; a run
# killed with SIGKILL and restarted gives identical bytes; verify prints its
# summary line; `make packing` titles its picture.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch pipeline
mk_scene=tiny
# data files whose bytes are the results (figures embed dates; the log has times)
sums() { (cd "$1" && find . -type f ! -name '*.pdf' ! -name '*.png' ! -name events.jsonl \
          ! -name '*.ckpt' ! -name '*.tmp.*' | LC_ALL=C sort | xargs sha256sum); }

# Files record the paths of their inputs, so every run whose bytes are
# compared happens in the same folder $root/w; results are kept by moving it.
mk DATA="$root/w" -j2 figures > "$root/a.log" 2>&1
check "make figures on the tiny scene succeeds" '[ $? -eq 0 ] || { tail -20 "$root/a.log"; false; }'
for f in 1 2 3 4; do
  check "fig$f.pdf and fig$f.png exist and are non-empty" \
    "[ -s $root/w/tiny/figures/fig$f.pdf ] && [ -s $root/w/tiny/figures/fig$f.png ]"
done

check "the p -> 0 fit uses the scene's extrapolate_p_max (default: all pressures)" \
  'grep -qx "# p_max: 1" "$root/w/tiny/zero.tsv"'
printf 'mu_list = 0.1\np_list = 1e-3 1e-4\nextrapolate_p_max = 5e-4\n' > "$root/pmax.scene"
check "jam_scene grid passes extrapolate_p_max to Make" \
  '"$BUILD/bin/jam_scene" grid "$root/pmax.scene" | grep -qx "SCENE_EXTRAP_P_MAX := 0.00050000000000000001"'

out=$(mk DATA="$root/w" -j2 figures 2>&1)
check "a second make figures does nothing" '! printf "%s" "$out" | grep -qE "jam_simulate|jam_extract|jam_aggregate|gnuplot -c"'

sums "$root/w" > "$root/a.sums"; mv "$root/w" "$root/a"
mk DATA="$root/w" -j1 figures > "$root/b.log" 2>&1
check "make -j1 and make -j2 give identical bytes" 'diff "$root/a.sums" <(sums "$root/w") > "$root/j.diff"'
rm -rf "$root/w"

# single-point rerun: which files changed?
mv "$root/a" "$root/w"
sleep 1.1
touch "$root/marker"
mk DATA="$root/w" point MU=1 P=1e-4 > "$root/p.log" 2>&1
check "make point MU=1 P=1e-4 succeeds" '[ $? -eq 0 ]'
changed=$(cd "$root/w" && find . -type f -newer "$root/marker" ! -name events.jsonl ! -name '*.pdf' ! -name '*.png' | LC_ALL=C sort)
bad=$(printf '%s\n' "$changed" | grep -vE '^\./tiny/(points/mu_1/p_1e-4/|points\.tsv|realizations\.tsv|zero\.tsv|muscale\.tsv)' || true)
check "make point reran only that point and the scene tables (others: ${bad:-none})" '[ -z "$bad" ]'
check "make point reran that point's packings" 'printf "%s\n" "$changed" | grep -q "mu_1/p_1e-4/r00.h5"'
check "make point gives back the same bytes" 'diff "$root/a.sums" <(sums "$root/w") > /dev/null'
mv "$root/w" "$root/a"

# SIGKILL in the middle of a sweep, then rerun.
( setsid make --no-print-directory BUILD="$BUILD" SCENE=tiny DATA="$root/w" -j2 tables > "$root/c.log" 2>&1 & echo $! > "$root/c.pid"; wait ) &
sleep 1.5
kill -KILL -- -"$(cat "$root/c.pid")" 2>/dev/null
wait
mk DATA="$root/w" -j2 figures > "$root/c2.log" 2>&1
check "a sweep killed with SIGKILL finishes when rerun" '[ $? -eq 0 ]'
check "...and gives identical bytes" 'diff "$root/a.sums" <(sums "$root/w") > /dev/null'

vout=$(mk DATA="$root/a" verify 2>&1)
check "make verify prints its summary line" 'printf "%s\n" "$vout" | grep -qE "^verify: [0-9]+ passed, [0-9]+ failed, [0-9]+ unresolved, [0-9]+ not checked$"'
stat=$(mk DATA="$root/a" status 2>&1)
check "make status reads the event log" 'printf "%s" "$stat" | grep -q "packings: 24 done of 24"'
pk=$(mk DATA="$root/a" V=1 packing MU=0.1 P=1e-3 R=00 2>&1)
check "make packing draws the picture" '[ -s "$root/a/tiny/points/mu_0.1/p_1e-3/r00.png" ] || { printf "%s\n" "$pk"; false; }'
check "...titled with mu, p and its unit, and the realization" \
  'printf "%s" "$pk" | grep -qF "μ = 0.1,  p/(E⟨d⟩) = 1×10^{-3},  realization 00"'

finish pipeline.sh
