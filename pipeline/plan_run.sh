#!/usr/bin/env bash
# plan_run.sh RUN -- MAKE -n ARGS...
# Writes down what one make invocation is about to do: runs its dry run and,
# for every pipeline step in it (a pipeline/run_step.sh line), appends a
# "planned" event carrying RUN to that step's event log.  jam_progress
# counts a run's steps and estimates its ETA from these events.
# pipeline/scene.mk calls it while reading the makefiles, before any step
# runs; the dry run's own messages are not wanted there.  The first record
# of the run in each log is its "environment" (pipeline/environment.sh: the
# compiler $CC, the versions of HDF5, GSL, gnuplot and glibc, the CPU, and
# whether the work tree has uncommitted changes), then its planned steps.
set -u
run=$1
shift
[ "${1:-}" = "--" ] && shift
# (through the environment: awk -v would undo the JSON's backslashes)
env_json=$("$(dirname "$0")/environment.sh" --json)
export JAM_ENV_FIELDS=${env_json#\{}
"$@" 2>/dev/null | awk -v run="$run" -v time="$(date -u +%Y-%m-%dT%H:%M:%S.%3NZ)" '
  function esc(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s); return s }
  $1 == "pipeline/run_step.sh" && NF >= 4 && !($2 in seen) {
    seen[$2] = 1
    printf "{\"time\":\"%s\",\"event\":\"environment\",\"run\":\"%s\",%s\n", time, esc(run), ENVIRON["JAM_ENV_FIELDS"] >> $2
  }
  $1 == "pipeline/run_step.sh" && NF >= 4 {
    printf "{\"time\":\"%s\",\"event\":\"planned\",\"tool\":\"%s\",\"target\":\"%s\",\"run\":\"%s\"}\n",
           time, esc($3), esc($4), esc(run) >> $2
  }'
exit 0
