#!/usr/bin/env bash
# slurm-submit.sh COMMAND... — run one pipeline step as a SLURM job and wait
# for it, so that `make -j64 SLURM=1 figures` drives a cluster with the same
# Make graph (and stays incremental).  Ctrl-C / TERM cancel the job
# (plain `sbatch --wait` would leave it running).  Job options come from
# $SLURM_SUBMIT_OPTS (e.g. "-p short --time=02:00:00").
# Exit: the job's exit code (sbatch --wait returns it; 1 if killed by a signal).
set -u
jidf=$(mktemp)
# shellcheck disable=SC2086
sbatch --wait --parsable --job-name=jam --output=/dev/null ${SLURM_SUBMIT_OPTS:-} \
  --wrap "$(printf '%q ' "$@")" > "$jidf" &
sp=$!
cancel() {
  j=$(cut -d';' -f1 "$jidf" 2>/dev/null)
  [ -n "$j" ] && scancel "$j"
  rm -f "$jidf"
  exit 130
}
trap cancel INT TERM HUP
wait $sp
rc=$?
rm -f "$jidf"
exit $rc
