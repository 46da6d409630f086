#!/usr/bin/env bash
# simulate_rolling.sh — rolling resistance from a scene key, end to end: the
# tiny scene with mu_roll > 0 runs through jam_simulate and makes a converged
# packing whose contact model names the rolling piece; the packing differs
# from the one without it; mu_roll = 0 written out is the scene without the
# key (same packing content, same per-point stamp); and a resumed run with
# rolling is the uninterrupted one, byte for byte.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
SIM=$(cd "$BUILD/bin" && pwd)/jam_simulate
CONTENT=$(cd "$BUILD/bin" && pwd)/jam_packing_content
SCENE_TOOL=$(cd "$BUILD/bin" && pwd)/jam_scene
TINY=$(pwd)/pipeline/scenes/tiny.scene
scratch simulate_rolling
{ cat "$TINY"; echo "mu_roll = 0.05"; } > "$root/roll.scene"
{ cat "$TINY"; echo "mu_roll = 0"; } > "$root/off.scene"
pt=(--mu 0.1 --p 1e-3 --realization 0 --quiet)

"$SIM" --scene "$root/roll.scene" "${pt[@]}" -o "$root/roll.h5"
check "mu_roll = 0.05: jam_simulate exits 0 with a packing" '[ $? -eq 0 ] && [ -s "$root/roll.h5" ]'
check "its contact model names the rolling piece" \
    '[ "$("$CONTENT" --meta force_kernel "$root/roll.h5")" = "hertz+mindlin-coulomb+none+elastic-plastic" ]'
check "its parameters record mu_roll" '[ "$("$CONTENT" --meta mu_roll "$root/roll.h5")" = "0.050000000000000003" ]'
check "it converged" '"$CONTENT" "$root/roll.h5" | grep -q "^converged 1$"'
"$SIM" --scene "$TINY" "${pt[@]}" -o "$root/plain.h5"
"$SIM" --scene "$root/off.scene" "${pt[@]}" -o "$root/off.h5"
check "rolling resistance changes the packing" \
    '! cmp -s <("$CONTENT" "$root/roll.h5") <("$CONTENT" "$root/plain.h5")'
check "mu_roll = 0: the packing of the scene without the key" \
    'cmp -s <("$CONTENT" "$root/off.h5") <("$CONTENT" "$root/plain.h5")'
check "mu_roll = 0: its model has no rolling piece" \
    '[ "$("$CONTENT" --meta force_kernel "$root/off.h5")" = "hertz+mindlin-coulomb+none" ]'
check "mu_roll = 0: the same per-point stamp" \
    'cmp -s <("$SCENE_TOOL" stamp "$TINY" 0.1 1e-3 2>&1) <("$SCENE_TOOL" stamp "$root/off.scene" 0.1 1e-3 2>&1)'
check "mu_roll > 0: a stamp of its own" \
    '! cmp -s <("$SCENE_TOOL" stamp "$TINY" 0.1 1e-3 2>&1) <("$SCENE_TOOL" stamp "$root/roll.scene" 0.1 1e-3 2>&1)'

# resume: stop after the first checkpoint, then finish from it
{ cat "$root/roll.scene"; echo "checkpoint_every = 500"; } > "$root/ck.scene"
"$SIM" --scene "$root/ck.scene" "${pt[@]}" -o "$root/ref.h5"
"$SIM" --scene "$root/ck.scene" "${pt[@]}" -o "$root/a.h5" --checkpoint "$root/a.ck" \
    --event-log "$root/a.log" 2> "$root/a.err" &
pid=$!
k=0
until grep -q '"event":"checkpoint"' "$root/a.log" 2> /dev/null || [ $k -gt 3000 ]; do
    sleep 0.01; k=$((k + 1))
done
kill -INT $pid 2> /dev/null; wait $pid; rc=$?
check "interrupted with a checkpoint (exit 7)" '[ $rc -eq 7 ] && [ -s "$root/a.ck" ]'
"$SIM" --scene "$root/ck.scene" "${pt[@]}" -o "$root/a.h5" --checkpoint "$root/a.ck" \
    --event-log "$root/a.log"
check "resumed from it" 'grep "\"event\":\"start\"" "$root/a.log" | tail -1 | grep -q "\"resumed_at_step\":[1-9]"'
check "resumed rolling run: the bytes of the uninterrupted one" 'cmp -s "$root/ref.h5" "$root/a.h5"'

finish simulate_rolling
