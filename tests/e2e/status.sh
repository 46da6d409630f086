#!/usr/bin/env bash
# status.sh — what `make status` (jam_log status) counts, on made-up event
# logs: a packing is done only if its file exists and its last event is a
# finish (exit 6, not converged, is done: kept, flagged); a packing that
# finished once and then failed, or whose file is gone, is not done; with
# --slurm, submit -> queued, job_start -> running, and the scheduler's
# answer (--jobs: squeue/sacct lines) decides for jobs in flight: PENDING,
# RUNNING, TIMEOUT, or gone from the queue without an end record.  The files
# are found under the log's folder even when the data folder was moved.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
BIN=$BUILD/bin
scratch status
# The log names its packings under /old/data (a folder since moved to $root/s).
S=$root/s P=/old/data/s/points/mu_0.1/p_1e-3
mkdir -p "$S/points/mu_0.1/p_1e-3"
for r in a b d f g h i j; do echo x > "$S/points/mu_0.1/p_1e-3/$r.h5"; done
T='"time":"2026-01-01T00:00:00.000Z"'
w() {   # w EVENT TARGET EXTRA: a run_step.sh line
  printf '{%s,"event":"%s","tool":"jam_simulate","target":"%s"%s}\n' "$T" "$1" "$P/$2.h5" "$3"
}
o() {   # o EVENT TARGET EXTRA: the simulator's own line
  printf '{%s,"event":"%s","tool":"jam_simulate","target":"%s","scene":"s"%s}\n' "$T" "$1" "$P/$2.h5" "$3"
}
j() {   # j EVENT TARGET JOB EXTRA: a SLURM job's line
  printf '{%s,"event":"%s","tool":"slurm","target":"%s","job":"%s"%s}\n' "$T" "$1" "$P/$2.h5" "$3" "$4"
}
{
  # a: done; b: done, then a rerun failed to submit (exit 2); c: done, file gone;
  # d: not converged (the wrapper's exit 6), kept; e: started, never ended
  for r in a b c; do w start $r ""; o start $r ',"kernel":"k"'; o finish $r ',"status":"ok","wall_s":2'; w finish $r ',"exit":0'; done
  w start b ""; w failure b ',"exit":2'
  w start d ""; o finish d ',"status":"not_converged","wall_s":4'; w failure d ',"exit":6'
  w start e ""; o start e ',"kernel":"k"'
} > "$root/local.jsonl"
cp "$root/local.jsonl" "$S/events.jsonl"
out=$("$BIN/jam_log" status --events "$S/events.jsonl" --expect 6)
check "local: 2 done (one not converged), 1 running, 1 failed, 1 missing (got: $out)" \
  'printf "%s\n" "$out" | grep -qx "packings: 2 done of 6, 1 running (or killed), 1 failed, 1 missing (finished once, file gone: make remakes them)"'
check "...says which did not converge" 'printf "%s\n" "$out" | grep -qx "1 of the done packings did not converge (kept, flagged)"'
check "...and names the failed one with its exit" 'printf "%s\n" "$out" | grep -qx "  failed: $P/b.h5: exit 2"'

{
  cat "$root/local.jsonl"
  # f: submitted, pending; g: running; h: the job logged its start before
  # the submitter its id; i: gone from the queue; j: killed at its time limit;
  # k: being submitted (no id yet)
  w start f ""; j submit f 11 ""
  w start g ""; j submit g 12 ""; j job_start g 12 ""; o start g ',"kernel":"k"'
  w start h ""; j job_start h 13 ""; j submit h 13 ',"job_log":"h.slurm.log"'
  w start i ""; j submit i 14 ""; j job_start i 14 ""
  w start j ""; j submit j 15 ""; j job_start j 15 ""
  w start k ""
} > "$S/events.jsonl"
out=$("$BIN/jam_log" status --events "$S/events.jsonl" --expect 11 --slurm)
check "slurm, the event log alone: 2 queued, 5 running (got: $(head -1 <<< "$out"))" \
  'printf "%s\n" "$out" | grep -qx "packings: 2 done of 11, 2 queued, 5 running, 1 failed, 1 missing (finished once, file gone: make remakes them) (queue: the event log)"'
printf '11 PENDING\n12 RUNNING\n13 RUNNING\n15 TIMEOUT\n' > "$root/jobs"
out=$("$BIN/jam_log" status --events "$S/events.jsonl" --expect 11 --slurm --jobs "$root/jobs" --queue-source squeue)
check "slurm, with the scheduler's answer: 2 queued, 3 running, 3 failed (got: $(head -1 <<< "$out"))" \
  'printf "%s\n" "$out" | grep -qx "packings: 2 done of 11, 2 queued, 3 running, 3 failed, 1 missing (finished once, file gone: make remakes them) (queue: squeue)"'
check "...a job gone from the queue is failed, with why" \
  'printf "%s\n" "$out" | grep -qx "  failed: $P/i.h5: job 14 gone from the queue without an end record" &&
   printf "%s\n" "$out" | grep -q "^1 job(s) left the queue without logging their end"'
check "...and one the scheduler killed, with its state" 'printf "%s\n" "$out" | grep -qx "  failed: $P/j.h5: job 15 TIMEOUT"'
# (a job listed later in the answer wins: squeue after sacct)
printf '11 COMPLETED\n11 PENDING\n12 RUNNING\n13 RUNNING\n14 RUNNING\n15 RUNNING\n' > "$root/jobs"
out=$("$BIN/jam_log" status --events "$S/events.jsonl" --expect 11 --slurm --jobs "$root/jobs")
check "...the last line about a job wins (got: $(head -1 <<< "$out"))" \
  'printf "%s\n" "$out" | grep -q "^packings: 2 done of 11, 2 queued, 5 running, 1 failed"'
"$BIN/jam_log" status --events "$S/events.jsonl" --slurm --jobs "$root/none" > /dev/null 2>&1
check "an unreadable --jobs file: exit 4" '[ $? -eq 4 ]'
finish status.sh
