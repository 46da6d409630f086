#!/usr/bin/env bash
# plan_run.sh RUN -- MAKE -n ARGS...
# Writes down what one make invocation is about to do: runs its dry run and,
# for every pipeline step in it (a pipeline/run_step.sh line), appends a
# "planned" event carrying RUN to that step's event log.  jam_progress
# counts a run's steps and estimates its ETA from these events.
# pipeline/scene.mk calls it while reading the makefiles, before any step
# runs; the dry run's own messages are not wanted there.
set -u
run=$1
shift
[ "${1:-}" = "--" ] && shift
"$@" 2>/dev/null | awk -v run="$run" -v time="$(date -u +%Y-%m-%dT%H:%M:%S.%3NZ)" '
  function esc(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s); return s }
  $1 == "pipeline/run_step.sh" && NF >= 4 {
    printf "{\"time\":\"%s\",\"event\":\"planned\",\"tool\":\"%s\",\"target\":\"%s\",\"run\":\"%s\"}\n",
           time, esc($3), esc($4), esc(run) >> $2
  }'
exit 0
