#!/usr/bin/env bash
# run_step.sh LOG TOOL TARGET -- COMMAND...
# Runs one pipeline step, appends its start and finish/failure events to the
# event log LOG (JSON Lines, one short write each with O_APPEND) with wall
# and CPU seconds, and prints its progress line (jam_progress: which step,
# its CPU seconds, how many of this make run's steps are done, the ETA) —
# on stderr when the step failed.  The step's own output passes through.
#
# From pipeline/scene.mk, in the environment: JAM_RUN names the make
# invocation (its events carry it; pipeline/plan_run.sh wrote its planned
# steps), JAM_PROGRESS the jam_progress program (unset: no progress line).
#
# For a launcher that runs the step elsewhere (pipeline/slurm-submit.sh),
# the command sees JAM_STEP_LOG, JAM_STEP_TOOL and JAM_STEP_TARGET, and may
# write "name value" lines (value as JSON) to the file $JAM_STEP_REPORT:
# cpu_s replaces the CPU seconds measured here (which do not see a job's
# processes), any other name is added to the finish/failure event (a job's
# id, queue wait and run time).
set -u
log=$1 tool=$2 target=$3
shift 3
[ "${1:-}" = "--" ] && shift
run=${JAM_RUN:-}
now() { date -u +%Y-%m-%dT%H:%M:%S.%3NZ; }
esc() { local s=${1//\\/\\\\}; printf '%s' "${s//\"/\\\"}"; }
run_field=; [ -n "$run" ] && run_field=",\"run\":\"$(esc "$run")\""
mkdir -p "$(dirname "$log")"
printf '{"time":"%s","event":"start","tool":"%s","target":"%s"%s}\n' \
  "$(now)" "$(esc "$tool")" "$(esc "$target")" "$run_field" >> "$log"
JAM_STEP_LOG=$log JAM_STEP_TOOL=$tool JAM_STEP_TARGET=$target
JAM_STEP_REPORT=${TMPDIR:-/tmp}/jam-step-report.$$.$RANDOM
export JAM_STEP_LOG JAM_STEP_TOOL JAM_STEP_TARGET JAM_STEP_REPORT
t0=$(date +%s.%N)
"$@"
rc=$?
t1=$(date +%s.%N)
# CPU of this shell's waited-for children (user + system, clock ticks):
# fields 16 and 17 of /proc/$$/stat, read by a builtin, because `times` in
# a $(...) reports the subshell, which has no children.
read -r -a stat < /proc/$$/stat
cpu=$(awk -v u="${stat[15]}" -v s="${stat[16]}" -v hz="$(getconf CLK_TCK)" \
      'BEGIN { printf "%.3f", (u + s) / hz }')
extra=
if [ -f "$JAM_STEP_REPORT" ]; then
  while read -r name value; do
    [ -n "$name" ] && [ -n "$value" ] || continue
    case $name in
      cpu_s) [[ $value =~ ^[0-9]+(\.[0-9]*)?$ ]] && cpu=$value ;;
      *[!a-z_]*) ;;
      *) extra+=",\"$name\":$value" ;;
    esac
  done < "$JAM_STEP_REPORT"
  rm -f "$JAM_STEP_REPORT"
fi
ev=finish; [ $rc -eq 0 ] || ev=failure
# The finish event and the progress line under one lock on the log, so that
# two steps ending together count as two and print in order.
exec {lock}>>"$log"
flock "$lock"
printf '{"time":"%s","event":"%s","tool":"%s","target":"%s","exit":%d,"wall_s":%s,"cpu_s":%s%s%s}\n' \
  "$(now)" "$ev" "$(esc "$tool")" "$(esc "$target")" "$rc" \
  "$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.3f", b-a}')" "$cpu" "$extra" "$run_field" >> "$log"
if [ -n "${JAM_PROGRESS:-}" ]; then
  if [ $rc -eq 0 ]; then
    "$JAM_PROGRESS" --events "$log" --run "$run" --target "$target"
  else
    "$JAM_PROGRESS" --events "$log" --run "$run" --target "$target" >&2
  fi
fi
exec {lock}>&-
exit $rc
