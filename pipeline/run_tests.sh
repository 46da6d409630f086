#!/usr/bin/env bash
# run_tests.sh UNIT_BINARIES... -- E2E_SCRIPTS...
# Runs every cmocka program and every end-to-end script, adds up cmocka's
# per-program counts (an e2e script counts as one test), and ends with the
# line "tests: N passed, M failed, K skipped".
#
# A cmocka test that calls skip() counts as skipped (cmocka's summary line
# "[  SKIPPED ] K test(s)"); an e2e script skips by exiting 77 (the automake
# convention), after saying why.  Any other non-zero exit is a failure.
# Exit 1 if anything failed; with REQUIRE_NO_SKIPS=1 (what CI sets) also if
# anything was skipped, so that a test which cannot run is never a pass.
set -u
readonly SKIP_EXIT=77
passed=0 failed=0 skipped=0 failing=() skipping=()
# count_of WORD TEXT: the number in cmocka's summary line "[  WORD  ] N test(s)"
count_of() {
  printf '%s\n' "$2" | sed -n "s/^\[  $1 *\] \([0-9][0-9]*\) test(s).*/\1/p" | awk '{s+=$1} END {print s+0}'
}
mode=unit
for t in "$@"; do
  if [ "$t" = "--" ]; then mode=e2e; continue; fi
  echo "== $t"
  if [ $mode = unit ]; then
    out=$("$t" 2>&1); rc=$?
    printf '%s\n' "$out"
    p=$(count_of PASSED "$out") f=$(count_of FAILED "$out") s=$(count_of SKIPPED "$out")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi   # crashed before its summary
    passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + s))
    [ "$f" -gt 0 ] && failing+=("$t")
    [ "$s" -gt 0 ] && skipping+=("$t ($s)")
  else
    bash "$t"; rc=$?
    case $rc in
      0) passed=$((passed + 1)) ;;
      "$SKIP_EXIT") skipped=$((skipped + 1)); skipping+=("$t") ;;
      *) failed=$((failed + 1)); failing+=("$t") ;;
    esac
  fi
done
[ ${#failing[@]} -gt 0 ] && printf 'failing: %s\n' "${failing[@]}"
[ ${#skipping[@]} -gt 0 ] && printf 'skipped: %s\n' "${skipping[@]}"
echo "tests: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ] || exit 1
if [ "${REQUIRE_NO_SKIPS:-0}" = 1 ] && [ "$skipped" -gt 0 ]; then
  echo "run_tests.sh: REQUIRE_NO_SKIPS=1 and $skipped test(s) skipped" >&2
  exit 1
fi
exit 0
