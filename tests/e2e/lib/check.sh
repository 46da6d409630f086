# check.sh — the preamble the end-to-end scripts share; sourced (after
# `here=$(cd "$(dirname "$0")" && pwd)`) as `. "$here/lib/check.sh"`.
#
# What a script gets:
#   BUILD           the build folder (default build), as the caller gave it
#   scratch NAME    makes the scratch folder $root under $TMPDIR (named NAME.*,
#                   so a leftover one says whose it is) and removes it on exit;
#                   a script with more to undo sets its own EXIT trap after
#                   this call, and removes $root there itself
#   workdir NAME    the same for a script that keeps $root for the repository
#                   (its own `root=$(cd "$here/../.." && pwd)`): the scratch
#                   folder is $tmp
#   ok MSG, bad MSG prints "ok   MSG" or "FAIL MSG", for a script that decides
#                   itself; bad counts the failure in $fails
#   check LABEL CONDITION
#                   evaluates CONDITION; prints "ok   - LABEL" or
#                   "FAIL - LABEL" and counts the failure in $fails
#   mk ARGS...      a top-level make of this repository (BUILD, and SCENE and
#                   DATA from $mk_scene and $mk_data where those are set, then
#                   ARGS): the make a user types, also under `make test`, where
#                   the outer make's MAKEFLAGS (its -s, its jobserver) would
#                   change what the inner one prints and runs
#   finish NAME [MORE]
#                   the summary line "NAME: all passed" or "NAME: N failed"
#                   (MORE appended, e.g. ", 2 known"); returns 0 if nothing
#                   failed, else 1, so that as the script's last command it is
#                   the exit status pipeline/run_tests.sh counts (a script that
#                   skips exits 77 after it by itself)
BUILD=${BUILD:-build}
fails=0

scratch() {
    root=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || { echo "FAIL - $1: no scratch folder"; exit 1; }
    trap 'rm -rf "$root"' EXIT
}

workdir() {
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || { echo "FAIL - $1: no scratch folder"; exit 1; }
    trap 'rm -rf "$tmp"' EXIT
}

ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fails=$((fails + 1)); }

check() {
    if eval "$2"; then echo "ok   - $1"; else echo "FAIL - $1"; fails=$((fails + 1)); fi
}

mk() {
    env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory BUILD="$BUILD" \
        ${mk_scene:+"SCENE=$mk_scene"} ${mk_data:+"DATA=$mk_data"} "$@"
}

finish() {
    if [ "$fails" -eq 0 ]; then echo "$1: all passed${2:-}"; else echo "$1: $fails failed${2:-}"; fi
    [ "$fails" -eq 0 ]
}
