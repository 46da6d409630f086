#!/usr/bin/env bash
# checkpoint_trace.sh — a checkpoint event carries the state the stopping
# rule last saw (time, p_dev, z_all, fres, tres, ke_n, fmean, rs_rate, stage,
# hold: docs/FORMATS.md section 8), so a run's log traces how it
# approaches the rule; checkpointing often does not change the packing (its
# content equals that of a run that never checkpoints); the trace ends where
# the run does: the last checkpoint is at or before the final step, its
# pressure within the rule's tolerance.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
B=$(cd "$BUILD/bin" && pwd)
scratch checkpoint_trace
cat > "$root/often.scene" <<'SCENE'
n = 64
hold_steps = 500
tol_force = 1e-4
max_steps = 2000000
checkpoint_every = 1000
SCENE
sed '/checkpoint_every/d' "$root/often.scene" > "$root/never.scene"
echo "checkpoint_every = 0" >> "$root/never.scene"
args=(--mu 0.1 --p 1e-4 --realization 1 --quiet)
"$B/jam_simulate" --scene "$root/often.scene" "${args[@]}" -o "$root/a.h5" --checkpoint "$root/a.ckpt" \
  --event-log "$root/a.jsonl"
check "a run checkpointing every 1000 steps succeeds" '[ $? -eq 0 ]'
"$B/jam_simulate" --scene "$root/never.scene" "${args[@]}" -o "$root/b.h5"
check "...and one that never checkpoints" '[ $? -eq 0 ]'
check "both make the same packing (content)" \
  'cmp -s <("$B/jam_packing_content" "$root/a.h5") <("$B/jam_packing_content" "$root/b.h5")'
n=$(grep -c '"event":"checkpoint"' "$root/a.jsonl")
steps=$("$B/jam_packing_content" "$root/a.h5" | awk '$1 == "steps" { print $2 }')
check "one checkpoint event per 1000 steps ($n for $steps steps)" '[ "$n" -eq $((steps / 1000)) ]'
for key in time p_dev z_all fres tres ke_n fmean rs_rate stage hold; do
  check "every checkpoint event has $key" \
    '[ "$(grep "\"event\":\"checkpoint\"" "$root/a.jsonl" | grep -c "\"$key\":")" -eq "$n" ]'
done
last=$(grep '"event":"checkpoint"' "$root/a.jsonl" | tail -1)
check "the last checkpoint: pressure within 1e-4 of the target" \
  'echo "$last" | grep -o "\"p_dev\":[^,]*" | cut -d: -f2 | awk "{ exit !(\$1 < 1e-4 && \$1 > -1e-4) }"'
check "z_all of the last checkpoint is a coordination number (0 < z < 7)" \
  'echo "$last" | grep -o "\"z_all\":[^,]*" | cut -d: -f2 | awk "{ exit !(\$1 > 0 && \$1 < 7) }"'
finish checkpoint_trace.sh
