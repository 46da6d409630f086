#!/usr/bin/env bash
# plan.sh — jam_plan (make plan) on synthetic event logs with a known cost
# law: a point the logs hold is predicted by its measured mean, a point they
# do not hold by the model, which recovers the law; the total and the
# ordering (most expensive first); bad input.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
P=$BUILD/bin/jam_plan
. "$here/lib/check.sh"
workdir plan
[ -x "$P" ] || { echo "FAIL $P not built"; exit 1; }

# The law: steps = 1000 p^-0.5 (mu does not matter), 20 ns per
# particle-step, N = 100; a +-10% alternation so that the model has scatter.
awk 'BEGIN { n = 0
    split("0.001 0.01 0.1 1 10", M, " "); split("1e-3 1e-4 1e-5", Q, " ")
    for (i = 1; i <= 5; i++) for (j = 1; j <= 3; j++) for (r = 0; r < 2; r++) {
        s = 1000 * Q[j] ^ -0.5 * (r ? 1.1 : 1 / 1.1); cpu = s * 100 * 20e-9
        printf "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":%s,\"p\":%s,\"n\":100,\"steps\":%.0f,\"cpu_s\":%.9g}\n", M[i], Q[j], s, cpu
        printf "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"target\":\"x\",\"exit\":0,\"wall_s\":1,\"cpu_s\":1}\n" } }' > "$tmp/events.jsonl"
printf 'n = 100\nmu_list = 0.01 3\np_list = 1e-4 1e-6\nrealizations = 4\n' > "$tmp/s.scene"
"$P" --scene "$tmp/s.scene" --events "$tmp/events.jsonl" --events "$tmp/none.jsonl" -j 2 \
    --tsv "$tmp/plan.tsv" > "$tmp/out" 2>&1
rc=$?
[ $rc -eq 0 ] && ok "plan: exit 0" || { bad "plan: exit $rc"; cat "$tmp/out"; }
grep -q "model: 30 finished packings" "$tmp/out" && ok "reads the simulator's finish events only" ||
    { bad "finish events"; cat "$tmp/out"; }
# (0.01, 1e-4): measured, mean of 1e5 x (1.1 + 1/1.1)/2 = 100454.5 steps,
# 0.2009 s per packing; (3, 1e-6): the model, 1e6 x lognormal mean factor
awk -F'\t' '!/^#/ && $1 == 0.01 && $2 == 1e-4 { if ($3 == 2 && $4 > 100454 && $4 < 100455 && $5 > 0.2009 && $5 < 0.201) ok = 1 }
    END { exit !ok }' "$tmp/plan.tsv" && ok "a logged point: its measured mean" || { bad "measured point"; cat "$tmp/plan.tsv"; }
awk -F'\t' '!/^#/ && $1 == 3 && $2 == 1e-6 { if ($3 == 0 && $4 > 0.97e6 && $4 < 1.06e6) ok = 1 }
    END { exit !ok }' "$tmp/plan.tsv" && ok "a new point: the model recovers the law" || { bad "model point"; cat "$tmp/plan.tsv"; }
first=$(awk -F'\t' '!/^#/ && !h { h = 1; next } !/^#/ { print $2; exit }' "$tmp/plan.tsv")
[ "$first" = "1e-06" ] && ok "most expensive first" || bad "order: first p = $first"
grep -Eq "^plan: CPU [0-9.]+ (s|min) \+- [0-9.]+ (s|min); wall .* at -j2" "$tmp/out" && ok "totals line" ||
    { bad "totals line"; cat "$tmp/out"; }
# bad input: no finished packing, a bad scene, a bad -j
: > "$tmp/empty.jsonl"
"$P" --scene "$tmp/s.scene" --events "$tmp/empty.jsonl" > /dev/null 2> "$tmp/err"
[ $? -eq 3 ] && grep -q "no finished jam_simulate packing" "$tmp/err" && ok "empty log: exit 3" || bad "empty log"
printf 'n = 100\nmu_lst = 1\n' > "$tmp/bad.scene"
"$P" --scene "$tmp/bad.scene" --events "$tmp/events.jsonl" > /dev/null 2>&1
[ $? -eq 3 ] && ok "bad scene: exit 3" || bad "bad scene"
"$P" --scene "$tmp/s.scene" --events "$tmp/events.jsonl" -j 0 > /dev/null 2>&1
[ $? -eq 3 ] && ok "-j 0: exit 3" || bad "-j 0"
"$P" --events "$tmp/events.jsonl" > /dev/null 2>&1
[ $? -eq 2 ] && ok "no scene: exit 2" || bad "no scene"
finish plan.sh
