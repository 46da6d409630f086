#!/usr/bin/env bash
# scratch_tmpdir.sh — tests put their scratch files under $TMPDIR (unset:
# /tmp), as a shared machine or a sandbox needs.  One unit program of each
# scratch helper (test_tmpdir.h: test_tsv; sim_fixtures.h: test_scene_extra)
# passes with TMPDIR set to a fresh folder and leaves it empty; test_fit_tools
# (its own helper) makes its folders there; each fails when TMPDIR names a
# folder that does not exist (so it did look there).  The e2e scripts are checked by reading them: every mktemp
# call either takes no template (GNU mktemp then uses $TMPDIR) or puts it
# under ${TMPDIR:-/tmp}, and no script names /tmp itself.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch scratch_tmpdir

for t in test_tsv test_scene_extra test_fit_tools; do
  bin=$BUILD/tests/$t
  check "$t is built" '[ -x "$bin" ]' || continue
  mkdir -p "$root/tmp_$t"
  if [ $t = test_fit_tools ]; then
    # it runs other tools, whose own failures it reports itself: here only
    # where its scratch folder goes (KEEP_TEST_DIRS keeps it to be seen)
    TMPDIR=$root/tmp_$t BUILD=$BUILD KEEP_TEST_DIRS=1 "$bin" > "$root/$t.out" 2>&1
    check "$t makes its scratch folders under TMPDIR" \
      '[ -n "$(find "$root/tmp_$t" -maxdepth 1 -name "test_fit_tools.*" -type d)" ]'
  else
    TMPDIR=$root/tmp_$t BUILD=$BUILD "$bin" > "$root/$t.out" 2>&1
    check "$t passes with TMPDIR set" '[ $? -eq 0 ] || { tail -5 "$root/$t.out"; false; }'
    check "$t leaves its TMPDIR empty" '[ -z "$(ls -A "$root/tmp_$t")" ]'
  fi
  TMPDIR=$root/no_such_dir BUILD=$BUILD "$bin" > "$root/$t.out" 2>&1
  check "$t fails when TMPDIR does not exist (it uses TMPDIR)" '[ $? -ne 0 ]'
done

for s in tests/e2e/*.sh tests/e2e/lib/*.sh tests/bench/run.sh; do
  [ "$s" = tests/e2e/scratch_tmpdir.sh ] && continue   # its patterns would match themselves
  bad=$(grep -n 'mktemp' "$s" | grep -v '^[0-9]*: *#' | grep -v 'mktemp -d)' | grep -v 'mktemp)' |
        grep -v 'mktemp -d "${TMPDIR:-/tmp}/')
  check "$s: mktemp honours TMPDIR" '[ -z "$bad" ] || { echo "  $bad"; false; }'
  bad=$(grep -n '[" =(]/tmp/' "$s" | grep -v '${TMPDIR:-/tmp}/' | grep -v '^[0-9]*: *#')
  check "$s: no literal /tmp" '[ -z "$bad" ] || { echo "  $bad"; false; }'
done

finish scratch_tmpdir
