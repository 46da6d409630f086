#!/usr/bin/env bash
# run_tests.sh UNIT_BINARIES... -- E2E_SCRIPTS...
# Runs every cmocka program and every end-to-end script, adds up cmocka's
# per-program counts (an e2e script counts as one test), and ends with the
# line "tests: N passed, M failed".
set -u
passed=0 failed=0 failing=()
mode=unit
for t in "$@"; do
  if [ "$t" = "--" ]; then mode=e2e; continue; fi
  echo "== $t"
  if [ $mode = unit ]; then
    out=$("$t" 2>&1); rc=$?
    printf '%s\n' "$out"
    p=$(printf '%s\n' "$out" | sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' | awk '{s+=$1} END {print s+0}')
    f=$(printf '%s\n' "$out" | sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' | awk '{s+=$1} END {print s+0}')
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi   # crashed before its summary
    passed=$((passed + p)); failed=$((failed + f))
    [ "$f" -gt 0 ] && failing+=("$t")
  else
    if bash "$t"; then passed=$((passed + 1)); else failed=$((failed + 1)); failing+=("$t"); fi
  fi
done
[ ${#failing[@]} -gt 0 ] && printf 'failing: %s\n' "${failing[@]}"
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
