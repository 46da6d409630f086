#!/usr/bin/env bash
# make_errors.sh — what `make` says to a wrong request, as a user types it:
#  - a bad scene (an unknown key, an empty file, a key given twice): the
#    scene's own error, named with file and line, is the only error message
#    (no jam_tsvcat usage after it), make fails, and nothing is left in the
#    data folder (no grid.mk, no empty grid.mk.tmp);
#  - `make packing` with R not a realization of the scene (R=0, R=07) or
#    MU not one of its mu: says what it must be (two digits, 00..01 for the
#    tiny scene), exit non-zero, nothing simulated; on success it prints the
#    picture's path, and the picture is there.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch make_errors
mk_data=$root/w

# bad_scene NAME TEXT MESSAGE: make tables on a scene of TEXT
bad_scene() {
  printf "$2" > "$root/$1.scene"
  mk SCENE="$1" SCENE_FILE="$root/$1.scene" tables > "$root/out" 2>&1; local rc=$?
  check "$1 scene: make fails" "[ $rc -ne 0 ]"
  check "$1 scene: its error, naming the file" "grep -qF -- \"$root/$1.scene$3\" \"$root/out\" || { cat \"$root/out\"; false; }"
  check "$1 scene: one error message, no usage dump" \
    "[ \$(grep -c 'error:' \"$root/out\") -eq 1 ] && ! grep -q 'usage:' \"$root/out\""
  check "$1 scene: no grid.mk nor grid.mk.tmp left" \
    "[ -z \"\$(find \"$root/w\" -name 'grid.mk*' 2>/dev/null)\" ]"
}
bad_scene unknown 'n = 64\nmu_list = 0.1\np_list = 1e-3\nfoo = 1\n' ":4: unknown key 'foo'"
bad_scene empty '' ": no 'key = value' line (the file is empty or only comments)"
bad_scene comments '# n = 64\n\n' ": no 'key = value' line"
bad_scene twice 'n = 64\nmu_list = 0.1\np_list = 1e-3\nn = 65\n' ":4: key 'n' given twice (first on line 1)"

# make packing on the tiny scene
mk_scene=tiny
for r in 0 07 1; do
  mk packing MU=0.1 P=1e-3 R=$r > "$root/out" 2>&1; rc=$?
  check "packing R=$r: refused, saying what R must be" \
    "[ $rc -ne 0 ] && grep -qF 'R=$r is not a realization of scene tiny: R is two digits, 00..01 (2 realizations)' \"$root/out\" || { cat \"$root/out\"; false; }"
done
mk packing MU=0.3 P=1e-3 R=00 > "$root/out" 2>&1; rc=$?
check "packing MU=0.3: refused, naming the scene's mu" \
  "[ $rc -ne 0 ] && grep -qF 'MU=0.3 is not a mu of scene tiny: one of 0.001 0.01 0.1 1 10 1000' \"$root/out\""
check "...nothing simulated" '[ -z "$(find "$root/w" -name "*.h5" 2>/dev/null)" ]'
mk packing MU=0.1 P=1e-3 R=01 > "$root/out" 2>&1; rc=$?
pic=$root/w/tiny/points/mu_0.1/p_1e-3/r01.png
check "packing R=01: made, its path printed" \
  "[ $rc -eq 0 ] && grep -qF 'packing: $pic (and ' \"$root/out\" && [ -s '$pic' ] || { cat \"$root/out\"; false; }"

finish make_errors
