#!/usr/bin/env bash
# slurm-submit.sh COMMAND... — run one pipeline step as a SLURM job and wait
# for it, so that `make -j200 SLURM=1 figures` drives a cluster with the same
# Make graph (and stays incremental).  docs/CLUSTER.md says how to use it.
#
# Started by pipeline/run_step.sh (the LAUNCH of scene.mk), it reads the
# step from JAM_STEP_LOG, JAM_STEP_TOOL, JAM_STEP_TARGET and JAM_RUN:
#  - the job's stdout and stderr go to the job log next to the target
#    (rNN.h5 -> rNN.slurm.log, appended, one header line per job); when the
#    job fails, its last lines are printed here, on stderr;
#  - the event log gets "submit" (here) and "job_start", "job_end" (from
#    the job, pipeline/slurm-job.sh), all with the job id;
#  - run_step.sh's finish event gets the job id, the queue wait (submit to
#    job start) and the run time apart, and as cpu_s the CPU seconds of the
#    tool's own end event (the simulator's), via $JAM_STEP_REPORT.
# Outside run_step.sh the job log is a temporary file, printed on failure.
# Ctrl-C / TERM / HUP cancel the job (plain `sbatch --wait` would leave it
# running) and wait up to 15 s for it to leave the queue (jam_simulate
# writes its checkpoint on the way out).  Job options come from
# $SLURM_SUBMIT_OPTS (e.g. "-p short --time=02:00:00").
# When SLURM cannot take the job (no client commands, no configuration, no
# controller, options refused) it says what to set or start.
# Exit: the job's exit code; 2 the job was not submitted; 130 cancelled;
# 1 the job ended without a record (killed by SLURM: time limit, memory,
# node failure), as `sbatch --wait` reports a job killed by a signal.
set -u
me=slurm-submit.sh
[ $# -ge 1 ] || { echo "usage: pipeline/slurm-submit.sh COMMAND..." >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
log=${JAM_STEP_LOG:-} tool=${JAM_STEP_TOOL:-${1##*/}} target=${JAM_STEP_TARGET:-} run=${JAM_RUN:-}
opts=${SLURM_SUBMIT_OPTS:-}
now() { date -u +%Y-%m-%dT%H:%M:%S.%3NZ; }
esc() { local s=${1//\\/\\\\}; printf '%s' "${s//\"/\\\"}"; }
run_field=; [ -n "$run" ] && run_field=",\"run\":\"$(esc "$run")\""
event() {   # event NAME EXTRA_FIELDS
  [ -n "$log" ] || return 0
  printf '{"time":"%s","event":"%s","tool":"slurm","target":"%s","job":"%s"%s%s}\n' \
    "$(now)" "$1" "$(esc "$target")" "$(esc "$job")" "$2" "$run_field" >> "$log"
}
# The configuration the clients read, and its controller, for the messages.
conf=${SLURM_CONF:-/etc/slurm/slurm.conf}
controller() {
  local host port
  host=$(sed -n 's/^[[:space:]]*\(SlurmctldHost\|ControlMachine\)[[:space:]]*=[[:space:]]*\([^[:space:](]*\).*/\2/p' \
         "$conf" 2>/dev/null | head -1)
  port=$(sed -n 's/^[[:space:]]*SlurmctldPort[[:space:]]*=[[:space:]]*\([0-9-]*\).*/\1/p' "$conf" 2>/dev/null | head -1)
  printf 'slurmctld on %s, port %s, from %s' "${host:-?}" "${port:-6817}" "$conf"
}

if ! command -v sbatch > /dev/null; then
  echo "$me: error: sbatch not found: SLURM=1 needs the SLURM client commands on PATH" \
       "(Debian: slurm-client; WITH_SLURM=1 pipeline/install-deps.sh installs them)," \
       "or run without SLURM=1" >&2
  exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/slurm-submit.XXXXXX") || exit 2
if [ -n "$target" ]; then
  joblog=${target%.h5}.slurm.log
  mkdir -p "$(dirname "$joblog")"
else
  joblog=$tmp/job.log
fi
jidf=$tmp/jobid errf=$tmp/sbatch.err
job= sp= teepid= errfd=
offset=0; [ -n "$log" ] && [ -f "$log" ] && offset=$(wc -l < "$log")
t_submit=$(date +%s.%N)
cancel() {
  trap '' INT TERM HUP
  job=$(cut -d';' -f1 "$jidf" 2>/dev/null)
  kill "$sp" 2>/dev/null
  if [ -n "$job" ]; then
    scancel "$job" 2>/dev/null
    event cancel ""
    # until the job has left the queue (its processes ended), 15 s at most
    for ((k = 0; k < 75; k++)); do
      state=$(squeue -h -j "$job" -o %T 2>/dev/null) || break
      [ -z "$state" ] && break
      sleep 0.2
    done
    echo "$me: cancelled job $job${target:+ ($target)}" >&2
  fi
  [ -n "${errfd:-}" ] && exec {errfd}>&-
  rm -rf "$tmp"
  exit 130
}
trap cancel INT TERM HUP

# sbatch's stderr is shown as it comes (retries while the controller is
# away) and kept, to explain a refusal.
exec {errfd}> >(tee "$errf" >&2)
teepid=$!
# shellcheck disable=SC2086
sbatch --wait --parsable --job-name=jam --output="$joblog" --open-mode=append $opts \
  "$here/slurm-job.sh" "$log" "$target" "$run" -- "$@" > "$jidf" 2>&$errfd &
sp=$!

# The job id as soon as sbatch prints it (it then waits for the job).
while [ ! -s "$jidf" ] && kill -0 "$sp" 2>/dev/null; do sleep 0.05; done
job=$(cut -d';' -f1 "$jidf" 2>/dev/null)
[ -n "$job" ] && event submit ",\"job_log\":\"$(esc "$joblog")\""
wait "$sp"
rc=$?
job=$(cut -d';' -f1 "$jidf" 2>/dev/null)
exec {errfd}>&-
wait "$teepid" 2>/dev/null

if [ -z "$job" ]; then   # not submitted: say why, and what to do
  err=$(cat "$errf" 2>/dev/null)
  what=${target:-$*}
  if grep -q "Could not establish a configuration source" <<< "$err"; then
    echo "$me: error: $what not submitted: the SLURM clients found no configuration" \
         "(SLURM_CONF is ${SLURM_CONF:+'$SLURM_CONF', }${SLURM_CONF:-unset}, $conf does not exist)." \
         "Set SLURM_CONF to the cluster's slurm.conf (export SLURM_CONF=/path/to/slurm.conf;" \
         "for the localhost cluster: eval \"\$(pipeline/slurm-local.sh start)\"), then rerun make." >&2
  elif grep -qiE "Unable to contact slurm controller|connect failure|Connection refused|Socket timed out|Zero Bytes were transmitted" <<< "$err"; then
    echo "$me: error: $what not submitted: the SLURM controller ($(controller)) does not answer." \
         "Check it with 'scontrol ping'; start it (the localhost cluster: pipeline/slurm-local.sh start DIR;" \
         "else ask the cluster's admins), then rerun the same make command:" \
         "the packings made so far are kept, and an interrupted one resumes from its checkpoint." >&2
  else
    echo "$me: error: $what not submitted: sbatch exited $rc${opts:+ (SLURM_SUBMIT_OPTS='$opts')}:" \
         "${err:-no message}" >&2
  fi
  rm -rf "$tmp"
  exit 2
fi

# What the job itself logged: its start (queue wait) and end (exit, run time).
line_of() {   # line_of EVENT [TOOL]: the last such line for this job/target after the submission
  [ -n "$log" ] && [ -f "$log" ] || return 0
  if [ "$1" = own ]; then   # the tool's own end event: it carries "status", not "exit"
    tail -n +$((offset + 1)) "$log" | grep -F "\"tool\":\"$(esc "$tool")\"" |
      grep -F "\"target\":\"$(esc "$target")\"" | grep -E '"event":"(finish|failure)"' |
      grep -F '"status":' | grep -vF '"exit":' | tail -1
  else
    tail -n +$((offset + 1)) "$log" | grep -F "\"event\":\"$1\"" | grep -F "\"job\":\"$job\"" | tail -1
  fi
}
num() { sed -n "s/.*\"$1\":\([0-9.eE+-]*\).*/\1/p" <<< "$2"; }
str() { sed -n "s/.*\"$1\":\"\([^\"]*\)\".*/\1/p" <<< "$2"; }
epoch() { [ -n "$1" ] && date -u -d "$(sed 's/T/ /; s/Z$//' <<< "$1")" +%s.%N 2>/dev/null; }
start_line=$(line_of job_start) end_line=$(line_of job_end) own_line=$(line_of own)
if [ -n "$end_line" ]; then
  rc=$(num exit "$end_line")
elif [ -n "$log" ] && { [ "$rc" -eq 0 ] || grep -q "no longer found" "$errf"; }; then
  # sbatch --wait says 0 for a job purged before it looked; the job did not log its end
  echo "$me: error: job $job${target:+ ($target)} ended without logging its end" \
       "(killed by SLURM? see 'sacct -j $job' and $joblog)" >&2
  [ "$rc" -eq 0 ] && rc=1
fi
if [ -n "${JAM_STEP_REPORT:-}" ]; then
  {
    echo "job \"$job\""
    t_start=$(epoch "$(str time "$start_line")")
    [ -n "$t_start" ] && awk -v a="$t_submit" -v b="$t_start" 'BEGIN { d = b - a; printf "queue_s %.3f\n", (d > 0 ? d : 0) }'
    r=$(num run_s "$end_line"); [ -n "$r" ] && echo "run_s $r"
    c=$(num cpu_s "$own_line"); [ -n "$c" ] || c=$(num cpu_s "$end_line")
    [ -n "$c" ] && echo "cpu_s $c"
  } > "$JAM_STEP_REPORT"
fi
if [ "$rc" -ne 0 ] && [ "$rc" -ne 6 ]; then   # 6: the simulator's "not converged, kept"
  echo "$me: job $job${target:+ ($target)} failed (exit $rc); the last lines of its output${target:+ ($joblog)}:" >&2
  if [ -r "$joblog" ]; then
    sed -n '/^== slurm job /h; /^== slurm job /!H; ${x;p}' "$joblog" | tail -n 20 | sed 's/^/  | /' >&2
  else
    echo "  (not readable from here)" >&2
  fi
fi
rm -rf "$tmp"
exit "$rc"
