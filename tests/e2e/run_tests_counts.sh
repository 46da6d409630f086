#!/usr/bin/env bash
# run_tests_counts.sh — pipeline/run_tests.sh counts what it runs: a real
# cmocka program with one passing, one skipped and one failing test, and e2e
# scripts that pass (exit 0), skip (exit 77) and fail (exit 1), each give the
# expected "tests: N passed, M failed, K skipped" line and exit status, and
# REQUIRE_NO_SKIPS=1 turns a skip into a non-zero exit.
set -u
RUN=${RUN_TESTS:-$(pwd)/pipeline/run_tests.sh}   # RUN_TESTS: try a mutant
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch run_tests_counts

# cmocka programs: pass+skip, and pass+skip+fail
cat > "$root/fake.c" <<'EOF'
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
static void passes(void **s) { (void)s; }
static void skips(void **s) { (void)s; skip(); }
static void fails(void **s) { (void)s; fail_msg("fails on purpose"); }
int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(passes), cmocka_unit_test(skips),
#ifdef WITH_FAILURE
        cmocka_unit_test(fails),
#endif
    };
    (void)fails;
    return cmocka_run_group_tests(tests, NULL, NULL);
}
EOF
${CC:-cc} -o "$root/pass_skip" "$root/fake.c" -lcmocka &&
  ${CC:-cc} -DWITH_FAILURE -o "$root/pass_skip_fail" "$root/fake.c" -lcmocka
check "the fake cmocka programs build" '[ -x "$root/pass_skip" ] && [ -x "$root/pass_skip_fail" ]'
printf 'exit 0\n' > "$root/e2e_pass.sh"
printf 'echo "skip - needs something"; exit 77\n' > "$root/e2e_skip.sh"
printf 'exit 1\n' > "$root/e2e_fail.sh"

# counts RC "SUMMARY" ENV... -- ARGS...: run_tests.sh exits RC and prints SUMMARY last
counts() {
  local name=$1 want_rc=$2 want=$3; shift 3
  local env=()
  while [ "$1" != "--" ]; do env+=("$1"); shift; done
  shift
  # the inner runs see only the ENV given here: CI's own REQUIRE_NO_SKIPS=1
  # must not turn the skips this test makes on purpose into failures
  env -u REQUIRE_NO_SKIPS "${env[@]}" bash "$RUN" "$@" > "$root/out" 2>&1; local rc=$?
  check "$name: exit $want_rc" "[ $rc -eq $want_rc ] || { echo \"  got $rc\"; false; }"
  check "$name: '$want'" "[ \"\$(tail -n 1 $root/out)\" = \"$want\" ] || { echo \"  got: \$(tail -n 1 $root/out)\"; false; }"
}
counts "cmocka skip" 0 "tests: 1 passed, 0 failed, 1 skipped" -- "$root/pass_skip"
check "cmocka skip: the program is named" 'grep -qF "skipped: $root/pass_skip (1)" "$root/out"'
counts "cmocka skip and failure" 1 "tests: 1 passed, 1 failed, 1 skipped" -- "$root/pass_skip_fail"
counts "e2e exit 77 is a skip" 0 "tests: 1 passed, 0 failed, 1 skipped" -- -- "$root/e2e_pass.sh" "$root/e2e_skip.sh"
check "e2e skip: the script is named" 'grep -qF "skipped: $root/e2e_skip.sh" "$root/out"'
counts "e2e exit 1 is a failure" 1 "tests: 1 passed, 1 failed, 0 skipped" -- -- "$root/e2e_pass.sh" "$root/e2e_fail.sh"
counts "both kinds added up" 0 "tests: 2 passed, 0 failed, 2 skipped" -- "$root/pass_skip" -- "$root/e2e_pass.sh" "$root/e2e_skip.sh"

# REQUIRE_NO_SKIPS=1: a skip fails the run, nothing skipped still passes
counts "REQUIRE_NO_SKIPS=1 with a skip" 1 "run_tests.sh: REQUIRE_NO_SKIPS=1 and 1 test(s) skipped" \
  REQUIRE_NO_SKIPS=1 -- -- "$root/e2e_pass.sh" "$root/e2e_skip.sh"
counts "REQUIRE_NO_SKIPS=1 without a skip" 0 "tests: 1 passed, 0 failed, 0 skipped" \
  REQUIRE_NO_SKIPS=1 -- -- "$root/e2e_pass.sh"

finish run_tests_counts
