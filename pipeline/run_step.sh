#!/usr/bin/env bash
# run_step.sh LOG TOOL TARGET -- COMMAND...
# Runs one pipeline step and appends start and finish/failure events (JSON
# Lines, one short write each with O_APPEND) with wall and CPU seconds.
set -u
log=$1 tool=$2 target=$3
shift 3
[ "${1:-}" = "--" ] && shift
now() { date -u +%Y-%m-%dT%H:%M:%S.%3NZ; }
esc() { local s=${1//\\/\\\\}; printf '%s' "${s//\"/\\\"}"; }
mkdir -p "$(dirname "$log")"
printf '{"time":"%s","event":"start","tool":"%s","target":"%s"}\n' \
  "$(now)" "$(esc "$tool")" "$(esc "$target")" >> "$log"
t0=$(date +%s.%N)
"$@"
rc=$?
t1=$(date +%s.%N)
# CPU of the children of this shell: user and system seconds from `times`.
cpu=$(times | tail -n 1 | awk '{ split($1,u,"m"); split($2,s,"m");
      sub("s","",u[2]); sub("s","",s[2]); printf "%.3f", u[1]*60+u[2]+s[1]*60+s[2] }')
ev=finish; [ $rc -eq 0 ] || ev=failure
printf '{"time":"%s","event":"%s","tool":"%s","target":"%s","exit":%d,"wall_s":%s,"cpu_s":%s}\n' \
  "$(now)" "$ev" "$(esc "$tool")" "$(esc "$target")" "$rc" \
  "$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf "%.3f", b-a}')" "$cpu" >> "$log"
exit $rc
