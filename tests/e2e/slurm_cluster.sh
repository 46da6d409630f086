#!/usr/bin/env bash
# slurm_cluster.sh — SLURM=1 against a real scheduler: a one-node cluster
# on localhost (pipeline/slurm-local.sh: slurmctld + slurmd, auth/none).
#   1. the tiny scene through SLURM gives the bytes of a local run; each
#      packing has its job log, the event log its jobs, make status the counts;
#      with a results ledger, the records of a local run;
#   2. SIGINT to make while jobs run (make status SLURM=1 sees them queued
#      and running): the queue is empty within 5 s, the running packings
#      leave checkpoints, and the rerun resumes to the bytes of a local run;
#   3. the controller stopped: make fails with a message that names the
#      controller and what to do, and nothing made is lost; started again,
#      the rerun finishes;
#   4. a job that fails: its own error text reaches make's stderr, and make
#      status counts it failed, not done.
# Without SLURM installed it exits 77 (a skip: slurm_wrapper.sh's stand-ins
# are then what ran); CI installs it (WITH_SLURM=1 pipeline/install-deps.sh).
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
for prog in slurmctld slurmd sbatch squeue scancel sinfo; do
  if ! command -v "$prog" > /dev/null; then
    echo "slurm_cluster.sh: SKIP: $prog not found (SLURM not installed: WITH_SLURM=1 bash" \
         "pipeline/install-deps.sh); only slurm_wrapper.sh's stand-ins ran"
    exit 77
  fi
done
t_begin=$(date +%s)
scratch slurm_cluster
cl=$root/cluster
mkpid=
cleanup() {
  [ -n "$mkpid" ] && kill -KILL -- -"$mkpid" 2>/dev/null
  pipeline/slurm-local.sh stop "$cl" 2>/dev/null
  rm -rf "$root"
}
trap cleanup EXIT
lap_t=$(date +%s)
lap() { local t; t=$(date +%s); echo "  ($1: $((t - lap_t)) s)"; lap_t=$t; }
sums() { (cd "$1" && find . -type f -name '*.h5' ! -name '*.ckpt' | LC_ALL=C sort | xargs sha256sum); }

# (two CPUs whatever the machine has: three jobs, one waits)
env_line=$(SLURM_LOCAL_CPUS=2 pipeline/slurm-local.sh start "$cl")
rc=$?
check "slurm-local.sh start: a node idle (exit $rc)" '[ $rc -eq 0 ]'
[ $rc -eq 0 ] || exit 1
eval "$env_line"
check "...SLURM_CONF names its slurm.conf" '[ "$SLURM_CONF" = "$cl/slurm.conf" ] && [ -f "$SLURM_CONF" ]'
check "...slurmctld and slurmd run from their pid files" \
  '[ "$(cat "/proc/$(cat "$cl/slurmctld.pid")/comm")" = slurmctld ] && [ "$(cat "/proc/$(cat "$cl/slurmd.pid")/comm")" = slurmd ]'
queue_empty() { [ -z "$(squeue -h -o %i 2>/dev/null)" ]; }
running_pid() {   # the process runs (a zombie does not)
  local s
  read -r s < "/proc/$1/stat" 2> /dev/null || return 1
  s=${s##*) }
  [ "${s%% *}" != Z ]
}
ctld_pid=$(cat "$cl/slurmctld.pid") d_pid=$(cat "$cl/slurmd.pid")

lap "cluster started"

# 1. The tiny scene.
mk SCENE=tiny DATA="$root/local" -j2 tables > "$root/local.log" 2>&1
check "local tiny run (the reference)" '[ $? -eq 0 ] || { tail -5 "$root/local.log"; false; }'
lap "tiny scene, local"
mk SCENE=tiny DATA="$root/s" SLURM=1 -j8 tables > "$root/s.out" 2> "$root/s.err"
rc=$?
lap "tiny scene under SLURM"
check "make SLURM=1 -j8 tables on the tiny scene: exit 0" '[ $rc -eq 0 ] || { tail -5 "$root/s.err"; false; }'
check "...the bytes of a local run" 'diff <(sums "$root/local") <(sums "$root/s") > /dev/null'
ev=$root/s/tiny/events.jsonl
check "...24 jobs: submit, job_start and job_end each with a job id" \
  'for e in submit job_start job_end; do
     [ "$(grep "\"event\":\"$e\"" "$ev" | grep -c "\"job\":\"[0-9][0-9]*\"")" -eq 24 ] || exit 1; done'
check "...every packing has its job log rNN.slurm.log" \
  '[ "$(find "$root/s" -name "r*.slurm.log" | xargs grep -l "^== slurm job [0-9]* on " | wc -l)" -eq 24 ]'
check "...the steps' finish events carry job, queue_s, run_s" \
  '[ "$(grep "\"event\":\"finish\"" "$ev" | grep "\"exit\":0" | grep -c "\"job\":\"[0-9]*\",\"queue_s\":[0-9.]*,\"run_s\":[0-9.]*")" -eq 24 ]'
check "...no stdout line but the progress lines" '! grep -vE "^\[ *[0-9]+/[0-9]+\] " "$root/s.out" | grep -q .'
out=$(mk SCENE=tiny DATA="$root/s" SLURM=1 -j8 tables 2>&1)
check "...a rerun with nothing to do prints nothing" '[ -z "$out" ]'
st=$(mk SCENE=tiny DATA="$root/s" SLURM=1 status 2>&1)
check "make status SLURM=1: 24 done, from squeue (got: $st)" \
  'printf "%s\n" "$st" | grep -q "^packings: 24 done of 24, 0 queued, 0 running, 0 failed (queue: squeue"'

lap "checks of the tiny run"

# 1b. The results ledger under SLURM (pipeline/ledger.mk): each packing's
# record is appended on make's machine as its statistics are extracted, as
# in a local run; the records are those of the local run's packings.
# (every field but cpu_s, the 6th, and the row's checksum, the last)
rows() { grep -hv '^#' "$1"/r0?.tsv | grep -v '^path' |
  awk -F'\t' -v OFS='\t' '{ $6 = ""; NF--; print }' | LC_ALL=C sort; }
mk SCENE=tiny DATA="$root/local" LEDGER_DIR="$root/lled" ledger > "$root/lled.log" 2>&1 &&
  mk SCENE=tiny DATA="$root/sl" LEDGER_DIR="$root/sled" ledger > "$root/sled.log" 2>&1 &&
  mk SCENE=tiny DATA="$root/sl" LEDGER_DIR="$root/sled" SLURM=1 -j8 tables > "$root/sl.log" 2>&1
check "SLURM=1 with a ledger: every packing recorded (24)" \
  '[ $? -eq 0 ] && [ "$(rows "$root/sled" | wc -l)" -eq 24 ] || { tail -5 "$root/sl.log"; false; }'
check "...the records of the local run (all but the CPU seconds)" 'diff <(rows "$root/lled") <(rows "$root/sled") > /dev/null'
lap "the ledger under SLURM"

# 2. SIGINT while jobs run: three packings of a couple of seconds on a
# node with two CPUs (one waits), checkpointing often.
cat > "$root/slurmslow.scene" <<'SCENE'
n = 300
mu_list = 0.5
p_list = 2e-5
realizations = 3
hold_steps = 5000
tol_force = 1e-4
max_steps = 2000000
checkpoint_every = 1000
SCENE
slow=(SCENE=slurmslow SCENE_FILE="$root/slurmslow.scene")
pt=slurmslow/points/mu_0.5/p_2e-5
mk "${slow[@]}" DATA="$root/slocal" -j3 "$root/slocal/$pt/point.tsv" > "$root/slocal.log" 2>&1
check "local run of the slow point (the reference)" '[ $? -eq 0 ] || { tail -5 "$root/slocal.log"; false; }'
sev=$root/ss/slurmslow/events.jsonl
# (in its own process group, as a terminal's foreground job; env restores
# SIGINT, which a job started with & has ignored)
setsid env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL --default-signal=INT make --no-print-directory BUILD="$BUILD" "${slow[@]}" DATA="$root/ss" SLURM=1 -j3 \
  "$root/ss/$pt/point.tsv" > "$root/ss.out" 2> "$root/ss.err" &
mkpid=$!
# until two jobs run and have checkpointed (30 s at most)
for ((k = 0; k < 300; k++)); do
  n_ck=$(grep -c '"event":"checkpoint"' "$sev" 2>/dev/null) n_js=$(grep -c '"event":"job_start"' "$sev" 2>/dev/null)
  [ "${n_ck:-0}" -ge 2 ] && [ "${n_js:-0}" -ge 2 ] && break
  sleep 0.1
done
st=$(mk "${slow[@]}" DATA="$root/ss" SLURM=1 status 2>&1)
check "make status SLURM=1 while jobs run: 1 queued, 2 running (got: $st)" \
  'printf "%s\n" "$st" | grep -q "^packings: 0 done of 3, 1 queued, 2 running, 0 failed (queue: squeue"'
running=$(squeue -h -t RUNNING -o %i | wc -l)
kill -INT -- -"$mkpid"
t_int=$(date +%s.%N)
for ((k = 0; k < 100; k++)); do queue_empty && break; sleep 0.1; done
t_empty=$(awk -v a="$t_int" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
check "SIGINT to make with $running jobs running: the queue is empty within 5 s ($t_empty s)" \
  'queue_empty && awk -v t="$t_empty" "BEGIN { exit !(t <= 5) }"'
wait "$mkpid"
rc=$?
mkpid=
check "...make stops with an error (exit $rc)" '[ $rc -ne 0 ]'
nck=$(find "$root/ss/$pt" -name 'r*.h5.ckpt' | wc -l)
check "...the running packings left checkpoints ($nck; $running were running)" '[ "$nck" -ge 1 ]'
check "...no more than were running" '[ "$nck" -le "$running" ]'
check "...and the simulator logged its interruption" \
  'grep "\"event\":\"failure\"" "$sev" | grep -q "\"status\":\"interrupted\""'
check "...the launcher says it cancelled the jobs" 'grep -q "slurm-submit.sh: cancelled job [0-9]" "$root/ss.err"'
mk "${slow[@]}" DATA="$root/ss" SLURM=1 -j3 "$root/ss/$pt/point.tsv" > "$root/ss2.out" 2> "$root/ss2.err"
check "the rerun finishes (exit $?)" '[ $? -eq 0 ] || { tail -5 "$root/ss2.err"; false; }'
check "...it resumed from the checkpoints" \
  '[ "$(grep "\"event\":\"start\"" "$sev" | grep -c "\"resumed_at_step\":[1-9]")" -eq "$nck" ]'
check "...to the bytes of a local run" 'diff <(sums "$root/slocal") <(sums "$root/ss") > /dev/null'
check "...and no checkpoint is left" '[ -z "$(find "$root/ss" -name "*.ckpt")" ]'

lap "SIGINT and rerun"

# 3. The controller stopped.
kill -TERM "$ctld_pid"
for ((k = 0; k < 100; k++)); do running_pid "$ctld_pid" || break; sleep 0.1; done
rm "$root/s/tiny/points/mu_1/p_1e-4/r01.h5"
sums "$root/s" > "$root/before.sums"
mk SCENE=tiny DATA="$root/s" SLURM=1 -j2 tables > "$root/c.out" 2> "$root/c.err"
rc=$?
check "controller stopped: make fails (exit $rc)" '[ $rc -ne 0 ]'
check "...naming the controller and what to do (got: $(grep slurm-submit "$root/c.err" | head -1))" \
  'grep -q "slurm-submit.sh: error: .*mu_1/p_1e-4/r01.h5 not submitted: the SLURM controller (slurmctld on localhost, port [0-9]*, from $cl/slurm.conf) does not answer.*start it.*rerun the same make command" "$root/c.err"'
check "...and nothing made is lost" 'diff "$root/before.sums" <(sums "$root/s") > /dev/null'
SLURM_LOCAL_CPUS=2 pipeline/slurm-local.sh start "$cl" > /dev/null
check "slurm-local.sh start on the same folder starts the controller again" '[ $? -eq 0 ]'
ctld_pid=$(cat "$cl/slurmctld.pid")
mk SCENE=tiny DATA="$root/s" SLURM=1 -j2 tables > "$root/c2.out" 2> "$root/c2.err"
check "...and the rerun makes the packing: the bytes of a local run" \
  '[ $? -eq 0 ] && diff <(sums "$root/local") <(sums "$root/s") > /dev/null'

lap "controller stopped, started, rerun"

# 4. A job that fails: a launcher that hands the simulator a bad number, as
# a broken scene would.
printf '#!/bin/sh\nexec "$@" --p nope\n' > "$root/bad_number"
chmod +x "$root/bad_number"
rm "$root/s/tiny/points/mu_10/p_1e-3/r00.h5"
mk SCENE=tiny DATA="$root/s" SLURM=1 LAUNCH="pipeline/slurm-submit.sh $root/bad_number" tables \
  > "$root/f.out" 2> "$root/f.err"
rc=$?
check "a failing job: make fails (exit $rc)" '[ $rc -ne 0 ]'
check "...and shows the job's own error text" \
  'grep -q "^  | jam_simulate: error: --p .nope." "$root/f.err" &&
   grep -q "slurm-submit.sh: job [0-9]* (.*mu_10/p_1e-3/r00.h5) failed (exit 3)" "$root/f.err"'
check "...kept in its job log" 'grep -q "^jam_simulate: error: --p .nope." "$root/s/tiny/points/mu_10/p_1e-3/r00.slurm.log"'
st=$(mk SCENE=tiny DATA="$root/s" SLURM=1 status 2>&1)
check "make status counts it failed, not done (got: $(printf "%s" "$st" | head -2 | tr "\n" " "))" \
  'printf "%s\n" "$st" | grep -q "^packings: 23 done of 24, 0 queued, 0 running, 1 failed" &&
   printf "%s\n" "$st" | grep -q "failed: .*mu_10/p_1e-3/r00.h5: .*nope"'

lap "a failing job"
pipeline/slurm-local.sh stop "$cl"
check "slurm-local.sh stop: both daemons gone, the folder too" \
  '! running_pid "$ctld_pid" && ! running_pid "$d_pid" && [ ! -d "$cl" ]'
finish slurm_cluster.sh " in $(( $(date +%s) - t_begin )) s"
