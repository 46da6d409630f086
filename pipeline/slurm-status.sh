#!/usr/bin/env bash
# slurm-status.sh JAM_LOG EVENTS EXPECT [LEDGER] — `make status SLURM=1`: asks the
# scheduler about this user's jobs (sacct for the ended ones, where
# accounting is on; squeue for the queued and running ones) and hands the
# answer to `jam_log status --slurm --jobs`, which counts queued, running,
# done and failed packings from it and the event log.  When neither
# answers, the counts come from the event log alone, and the line says so.
# LEDGER packings of the results ledger, not simulated here, count as done.
set -u
[ $# -eq 3 ] || [ $# -eq 4 ] || { echo "usage: pipeline/slurm-status.sh JAM_LOG EVENTS EXPECT [LEDGER]" >&2; exit 2; }
jam_log=$1 events=$2 expect=$3 ledger=${4:-0}
user=$(id -un)
jobs=$(mktemp "${TMPDIR:-/tmp}/slurm-status.XXXXXX") || exit 4
trap 'rm -f "$jobs"' EXIT
source=
if command -v sacct > /dev/null &&
   out=$(sacct -n -X -P -u "$user" -o JobID,State -S now-30days 2> /dev/null); then
  printf '%s\n' "$out" | tr '|' ' ' >> "$jobs"
  source=sacct
fi
if ! command -v squeue > /dev/null; then
  why="squeue not found"
elif out=$(squeue -h -u "$user" -o '%i %T' 2>&1); then
  printf '%s\n' "$out" >> "$jobs"
  source=squeue${source:+ and $source}
else
  why="squeue: $(printf '%s\n' "$out" | head -1)"
fi
if [ -n "${why:-}" ] && [ -z "$source" ]; then
  "$jam_log" status --events "$events" --expect "$expect" --ledger "$ledger" --slurm \
    --queue-source "the event log; $why"
else
  "$jam_log" status --events "$events" --expect "$expect" --ledger "$ledger" --slurm --jobs "$jobs" \
    --queue-source "$source${why:+; $why}"
fi
