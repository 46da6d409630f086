#!/usr/bin/env bash
# slurm-job.sh LOG TARGET RUN -- COMMAND... — the job's side of
# pipeline/slurm-submit.sh: the batch script sbatch runs on the node (in
# the submitting folder, so relative paths hold).  It appends "job_start"
# and "job_end" events for TARGET to the event log LOG (tool "slurm", the
# job id, the node; job_end: the command's exit, its run time and CPU
# seconds), heads the job's output (the job log) with one line naming the
# job, and runs COMMAND.  A signal from scancel or a time limit reaches
# COMMAND (jam_simulate writes its checkpoint and exits 7) and the end is
# still logged.  LOG empty: no events.  Exit: COMMAND's.
set -u
log=$1 target=$2 run=$3
shift 3
[ "${1:-}" = "--" ] && shift
job=${SLURM_JOB_ID:-}
node=$(hostname -s 2>/dev/null || hostname)
now() { date -u +%Y-%m-%dT%H:%M:%S.%3NZ; }
esc() { local s=${1//\\/\\\\}; printf '%s' "${s//\"/\\\"}"; }
run_field=; [ -n "$run" ] && run_field=",\"run\":\"$(esc "$run")\""
event() {   # event NAME EXTRA_FIELDS
  [ -n "$log" ] || return 0
  printf '{"time":"%s","event":"%s","tool":"slurm","target":"%s","job":"%s","node":"%s"%s%s}\n' \
    "$(now)" "$1" "$(esc "$target")" "$(esc "$job")" "$(esc "$node")" "$2" "$run_field" >> "$log"
}
echo "== slurm job $job on $node, $(now): ${1##*/}"
event job_start ""
t0=$(date +%s.%N)
"$@" &
child=$!
trap 'kill -TERM "$child" 2>/dev/null' TERM INT
wait "$child"
rc=$?
while kill -0 "$child" 2>/dev/null; do   # a signal ended the wait, not the command
  wait "$child"
  rc=$?
done
t1=$(date +%s.%N)
read -r -a stat < /proc/$$/stat
cpu=$(awk -v u="${stat[15]}" -v s="${stat[16]}" -v hz="$(getconf CLK_TCK)" \
      'BEGIN { printf "%.3f", (u + s) / hz }')
event job_end "$(printf ',"exit":%d,"run_s":%s,"cpu_s":%s' "$rc" \
  "$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.3f", b-a}')" "$cpu")"
exit $rc
