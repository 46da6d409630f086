#!/usr/bin/env bash
# stale_tables.sh — a table never outlives a deleted input.  On the tiny
# scene: `make point MU=0.1 P=1e-3` with a simulator that fails removes that
# point's packings and fails; while it still fails, `make -q figures` says
# out of date and `make verify` refuses (exits non-zero, no verdicts); once
# the simulator works again, `make figures` reruns the point's packings and
# the tables are remade from them and hold the point again.
#
# The failing simulator is a launcher the test controls: LAUNCH prefixes
# every jam_simulate command (pipeline/scene.mk; SLURM=1 sets it to the
# SLURM wrapper), so LAUNCH=broken_simulator makes every packing fail.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch stale_tables
mk_scene=tiny mk_data=$root/w
newer() { [ -e "$1" ] && [ -e "$2" ] && [ "$1" -nt "$2" ]; }   # (test -nt alone: true if $2 is missing)
point=$root/w/tiny/points/mu_0.1/p_1e-3
broken=$root/broken_simulator
printf '#!/bin/sh\necho "broken_simulator: failing on purpose" >&2\nexit 5\n' > "$broken"
chmod +x "$broken"
# rows of a scene table for mu = 0.1, p = 1e-3 (columns named by its header)
rows() { awk -F'\t' '!/^#/ && !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
                     !/^#/ && $c["mu"] == 0.1 && $c["p_target"] == 0.001' "$1" | wc -l; }

mk -j2 figures > "$root/first.log" 2>&1
check "make figures on the tiny scene succeeds" '[ $? -eq 0 ] || { tail -20 "$root/first.log"; false; }'
check "points.tsv holds mu = 0.1, p = 1e-3" '[ "$(rows "$root/w/tiny/points.tsv")" -eq 1 ]'

mk point MU=0.1 P=1e-3 LAUNCH="$broken" > "$root/point.log" 2>&1
rc=$?
check "make point with a failing simulator fails (exit $rc)" '[ $rc -ne 0 ]'
check "...and its message is shown" 'grep -q "broken_simulator: failing on purpose" "$root/point.log"'
check "...and the point's packings are gone" '! ls "$point"/r*.h5 > /dev/null 2>&1'

mk -q figures > /dev/null 2>&1; rc=$?
check "make -q figures: the figures are out of date (exit $rc)" '[ $rc -eq 1 ]'
out=$(mk verify LAUNCH="$broken" 2>&1); rc=$?
check "make verify refuses while the point's packings cannot be made (exit $rc)" \
  '[ $rc -ne 0 ] && ! printf "%s\n" "$out" | grep -q "^verify: "'

touch "$root/restored"
sleep 1.1   # file times: what is remade below is newer than the marker
mk -j2 figures > "$root/after.log" 2>&1
rc=$?
check "make figures with the simulator restored succeeds (exit $rc)" '[ $rc -eq 0 ] || { tail -20 "$root/after.log"; false; }'
check "...and reran that point's packings" \
  'newer "$point/r00.h5" "$root/restored" && newer "$point/r01.h5" "$root/restored"'
check "...and printed their progress lines" 'grep -qE "^\[ *[0-9]+/[0-9]+\] simulate mu=0\.1 p=1e-3 r0[01] " "$root/after.log"'
for t in points realizations zero muscale; do
  check "...and remade $t.tsv from them" 'newer "$root/w/tiny/$t.tsv" "$point/r01.h5" && newer "$root/w/tiny/$t.tsv" "$point/r00.h5"'
done
check "points.tsv holds the point again" '[ "$(rows "$root/w/tiny/points.tsv")" -eq 1 ]'
check "realizations.tsv holds its two packings" '[ "$(rows "$root/w/tiny/realizations.tsv")" -eq 2 ]'
for f in 1 3 4; do   # (Fig. 2 shows the lowest pressure only)
  check "fig$f.png is newer than the new packings" 'newer "$root/w/tiny/figures/fig$f.png" "$point/r00.h5"'
done
out=$(mk verify 2>&1)
check "make verify then reports (its summary line)" 'printf "%s\n" "$out" | grep -qE "^verify: [0-9]+ passed"'

finish stale_tables.sh
