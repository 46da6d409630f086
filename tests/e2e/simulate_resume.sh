#!/usr/bin/env bash
# simulate_resume.sh — checkpoints of jam_simulate: a run stopped by SIGINT
# (or SIGTERM) exits 7 with its checkpoint and no output; rerunning the same
# command resumes and gives the bytes of an uninterrupted run, also after a
# SIGKILL between checkpoints and across several interruptions; a
# checkpoint made with other parameters is ignored with a warning.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
SIM=$(cd "$BUILD/bin" && pwd)/jam_simulate
TINY=$(pwd)/pipeline/scenes/tiny.scene
scratch simulate_resume
pids=()
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$root"' EXIT
# a point that takes ~1e5 steps (a couple of seconds), checkpointing often
cat > "$root/slow.scene" <<'SCENE'
n = 200
hold_steps = 5000
tol_force = 1e-4
max_steps = 2000000
checkpoint_every = 1000
SCENE
args=(--scene "$root/slow.scene" --mu 0.5 --p 1e-4 --realization 3 --quiet)
# wait_ckpt LOG N: until LOG holds N checkpoint events (30 s at most)
n_ckpt() { local c; c=$(grep -c '"event":"checkpoint"' "$1" 2>/dev/null); echo "${c:-0}"; }
wait_ckpt() {
  local k=0
  while [ "$(n_ckpt "$1")" -lt "$2" ]; do
    sleep 0.01; k=$((k+1)); [ $k -gt 3000 ] && return 1
  done
}

"$SIM" "${args[@]}" -o "$root/ref.h5"
check "uninterrupted run converges" '[ $? -eq 0 ] && [ -s "$root/ref.h5" ]'

# 1. SIGINT after the first checkpoint, then resume
"$SIM" "${args[@]}" -o "$root/a.h5" --checkpoint "$root/a.ck" --event-log "$root/a.log" 2> "$root/a.err" &
pid=$!; pids+=($pid)
wait_ckpt "$root/a.log" 1; kill -INT $pid; wait $pid; rc=$?
check "SIGINT: exit code 7" '[ $rc -eq 7 ] && grep -q "interrupted by signal 2" "$root/a.err"'
check "SIGINT: checkpoint kept, no output written" '[ -s "$root/a.ck" ] && [ ! -e "$root/a.h5" ]'
check "SIGINT: failure event says interrupted" 'grep "\"event\":\"failure\"" "$root/a.log" | grep -q "\"status\":\"interrupted\""'
"$SIM" "${args[@]}" -o "$root/a.h5" --checkpoint "$root/a.ck" --event-log "$root/a.log"
check "resumed run exits 0" '[ $? -eq 0 ]'
check "it did resume (resumed_at_step > 0)" 'grep "\"event\":\"start\"" "$root/a.log" | tail -1 | grep -q "\"resumed_at_step\":[1-9]"'
check "resume after SIGINT: identical bytes" 'cmp -s "$root/ref.h5" "$root/a.h5"'
check "checkpoint removed after success" '[ ! -e "$root/a.ck" ]'

# 2. SIGTERM, then SIGKILL of the resumed run between checkpoints, then finish
"$SIM" "${args[@]}" -o "$root/b.h5" --checkpoint "$root/b.ck" --event-log "$root/b.log" 2>> "$root/b.err" &
pid=$!; pids+=($pid)
wait_ckpt "$root/b.log" 2; kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM: exit code 7" '[ $rc -eq 7 ] && [ -s "$root/b.ck" ]'
n_before=$(n_ckpt "$root/b.log")
"$SIM" "${args[@]}" -o "$root/b.h5" --checkpoint "$root/b.ck" --event-log "$root/b.log" 2>> "$root/b.err" &
pid=$!; pids+=($pid)
wait_ckpt "$root/b.log" $((n_before + 5)); sleep 0.003; kill -KILL $pid; wait $pid 2>/dev/null; rc=$?
check "SIGKILL: killed, no output" '[ $rc -eq 137 ] && [ ! -e "$root/b.h5" ] && [ -s "$root/b.ck" ]'
"$SIM" "${args[@]}" -o "$root/b.h5" --checkpoint "$root/b.ck" --event-log "$root/b.log"
check "run after SIGKILL exits 0" '[ $? -eq 0 ]'
check "... resuming from a later checkpoint" \
  'grep "\"event\":\"start\"" "$root/b.log" | tail -1 | grep -Eq "\"resumed_at_step\":[1-9][0-9]{3,}"'
check "SIGTERM + SIGKILL + resume: identical bytes" 'cmp -s "$root/ref.h5" "$root/b.h5"'

# 3. a checkpoint of other parameters is ignored (warning), result as fresh
"$SIM" "${args[@]}" -o "$root/c.h5" --checkpoint "$root/c.ck" --event-log "$root/c.log" 2> "$root/c1.err" &
pid=$!; pids+=($pid)
wait_ckpt "$root/c.log" 1; kill -INT $pid; wait $pid
"$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 --realization 0 --quiet -o "$root/t.h5"
"$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 --realization 0 --quiet -o "$root/t2.h5" \
    --checkpoint "$root/c.ck" 2> "$root/c.err"
check "foreign checkpoint: exit 0 with a warning" '[ $? -eq 0 ] && grep -q "ignoring checkpoint" "$root/c.err"'
check "foreign checkpoint: result as a fresh run" 'cmp -s "$root/t.h5" "$root/t2.h5"'

finish simulate_resume
