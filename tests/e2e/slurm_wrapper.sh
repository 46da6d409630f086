#!/usr/bin/env bash
# slurm_wrapper.sh — pipeline/slurm-submit.sh against stand-ins for sbatch,
# scancel and squeue (no scheduler): the job's exit code comes back,
# arguments survive, the job's output lands in its job log and a failure
# prints its last lines, the step's finish event gets the job id and the
# simulator's CPU seconds, Ctrl-C cancels the job, and the messages for a
# missing configuration and a controller that does not answer.  Then, only
# where SLURM is not installed (slurm_cluster.sh, the real scheduler, skips
# there), `make SLURM=1` on the tiny scene through the stand-ins gives the
# bytes of a local run.  It says which of the two ran.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
BIN=$BUILD/bin
scratch slurm_wrapper
trap '[ -f "$root/job.pid" ] && kill "$(cat "$root/job.pid")" 2>/dev/null; rm -rf "$root"' EXIT
echo "slurm_wrapper.sh: stand-ins for sbatch, scancel and squeue, not a scheduler" \
     "(tests/e2e/slurm_cluster.sh runs a real one)"
mkdir -p "$root/bin"
# sbatch stand-in: --wait --parsable ... --output=F ... SCRIPT ARGS; prints
# a job id, runs SCRIPT with its output appended to F; MOCK_SBATCH_ERROR:
# print it and exit 1 without a job, as sbatch does when it cannot submit.
cat > "$root/bin/sbatch" <<'SB'
#!/usr/bin/env bash
if [ -n "${MOCK_SBATCH_ERROR:-}" ]; then echo "sbatch: error: $MOCK_SBATCH_ERROR" >&2; exit 1; fi
out=/dev/null
while [ $# -gt 0 ]; do
  case "$1" in --output=*) out=${1#--output=}; shift ;; -*) shift ;; *) break ;; esac
done
echo "4242"
echo "$*" >> "$MOCK_LOG"
SLURM_JOB_ID=4242 bash "$@" >> "$out" 2>&1 &
echo $! > "$MOCK_DIR/job.pid"
wait $!
SB
cat > "$root/bin/scancel" <<'SC'
#!/usr/bin/env bash
echo "scancel $*" >> "$MOCK_LOG"
kill -TERM "$(cat "$MOCK_DIR/job.pid")" 2>/dev/null
exit 0
SC
printf '#!/bin/sh\nexit 0\n' > "$root/bin/squeue"
chmod +x "$root/bin/sbatch" "$root/bin/scancel" "$root/bin/squeue"
export PATH="$root/bin:$PATH" MOCK_LOG="$root/mock.log" MOCK_DIR="$root"

pipeline/slurm-submit.sh true
check "a job that succeeds exits 0" '[ $? -eq 0 ]'
pipeline/slurm-submit.sh bash -c 'exit 3' 2> "$root/e3"
check "a job's exit code comes back (3)" '[ $? -eq 3 ]'
pipeline/slurm-submit.sh bash -c '[ "$1" = "two words" ]' _ 'two words'
check "arguments with spaces reach the job" '[ $? -eq 0 ]'

# One packing as the pipeline runs it (run_step.sh, then the launcher).
log=$root/ev.jsonl pk=$root/pt/r00.h5
mkdir -p "$root/pt"
pipeline/run_step.sh "$log" jam_simulate "$pk" -- pipeline/slurm-submit.sh "$BIN/jam_simulate" \
  --scene pipeline/scenes/tiny.scene --mu 0.1 --p 1e-3 --realization 0 -o "$pk" --event-log "$log" --quiet
check "a packing through the launcher: exit 0, the file written" '[ $? -eq 0 ] && [ -s "$pk" ]'
check "its job log r00.slurm.log names the job" 'grep -q "^== slurm job 4242 on " "$root/pt/r00.slurm.log"'
check "the event log has submit, job_start and job_end with the job id" \
  'for e in submit job_start job_end; do grep "\"event\":\"$e\"" "$log" | grep -q "\"job\":\"4242\"" || exit 1; done'
fin=$(grep '"event":"finish"' "$log" | grep '"exit":0' | tail -1)
own_cpu=$(grep '"event":"finish"' "$log" | grep '"status":' | sed 's/.*"cpu_s":\([0-9.]*\).*/\1/')
check "the step's finish has the job, queue wait and run time apart (got: $fin)" \
  'printf "%s" "$fin" | grep -q "\"job\":\"4242\",\"queue_s\":[0-9.]*,\"run_s\":[0-9.]*"'
check "...and the simulator's own CPU seconds ($own_cpu)" 'printf "%s" "$fin" | grep -qF "\"cpu_s\":$own_cpu,"'

# A job that fails shows its own error text (and keeps it in its log).
pf=$root/pt/r01.h5
pipeline/run_step.sh "$log" jam_simulate "$pf" -- pipeline/slurm-submit.sh "$BIN/jam_simulate" \
  --scene "$root/nope.scene" --mu 0.1 --p 1e-3 --realization 1 -o "$pf" --event-log "$log" --quiet \
  > "$root/f.out" 2> "$root/f.err"
rc=$?
check "a failing job: the simulator's exit (4) comes back" '[ $rc -eq 4 ]'
check "...its error text is printed, with the job log named" \
  'grep -q "failed (exit 4); the last lines of its output ($root/pt/r01.slurm.log)" "$root/f.err" &&
   grep -q "^  | jam_simulate: error: .*nope.scene" "$root/f.err"'
check "...and kept in the job log" 'grep -q "^jam_simulate: error: .*nope.scene" "$root/pt/r01.slurm.log"'

# (timeout delivers SIGINT as a terminal would; a job started with & would
# have SIGINT ignored.)
timeout --preserve-status -s INT 2 pipeline/slurm-submit.sh sleep 30 2> /dev/null
rc=$?
check "Ctrl-C cancels the job (scancel 4242) and exits 130" 'grep -qx "scancel 4242" "$MOCK_LOG" && [ $rc -eq 130 ]'

MOCK_SBATCH_ERROR="Could not establish a configuration source" pipeline/slurm-submit.sh true 2> "$root/c.err"
rc=$?
check "no configuration: exit 2, says to set SLURM_CONF (got: $(tail -1 "$root/c.err"))" \
  '[ $rc -eq 2 ] && grep -q "found no configuration.*Set SLURM_CONF" "$root/c.err"'
printf 'SlurmctldHost=ctl.example\nSlurmctldPort=7777\n' > "$root/slurm.conf"
SLURM_CONF=$root/slurm.conf MOCK_SBATCH_ERROR="Batch job submission failed: Unable to contact slurm controller (connect failure)" \
  pipeline/slurm-submit.sh true 2> "$root/d.err"
rc=$?
check "controller away: exit 2, names it and says what to do (got: $(tail -1 "$root/d.err"))" \
  '[ $rc -eq 2 ] && grep -q "slurmctld on ctl.example, port 7777, from $root/slurm.conf) does not answer.*scontrol ping.*rerun" "$root/d.err"'

if command -v slurmctld > /dev/null && command -v slurmd > /dev/null && command -v sbatch > /dev/null; then
  echo "slurm_wrapper.sh: SLURM is installed: make SLURM=1 is left to slurm_cluster.sh (the real scheduler)"
else
  echo "slurm_wrapper.sh: SLURM is not installed: make SLURM=1 runs through the stand-ins here" \
       "(slurm_cluster.sh, the real scheduler, skipped)"
  mk SCENE=tiny DATA="$root/w" tables > "$root/local.log" 2>&1
  sums() { (cd "$1" && find . -type f -name '*.h5' ! -name '*.ckpt' | LC_ALL=C sort | xargs sha256sum); }
  sums "$root/w" > "$root/local.sums"
  rm -rf "$root/w"
  : > "$MOCK_LOG"
  mk SCENE=tiny DATA="$root/w" SLURM=1 -j2 tables > "$root/slurm.log" 2>&1
  check "make SLURM=1 tables succeeds (stand-ins)" '[ $? -eq 0 ]'
  check "every packing went through sbatch (stand-ins)" '[ "$(grep -c jam_simulate "$MOCK_LOG")" -eq 24 ]'
  check "SLURM=1 gives the bytes of a local run (stand-ins)" 'diff "$root/local.sums" <(sums "$root/w") > /dev/null'
fi
finish slurm_wrapper.sh
