#!/usr/bin/env bash
# simulate_errors.sh — every bad input to jam_simulate gives its documented
# exit code (2 usage, 3 bad input, 4 I/O) and a message saying what is wrong,
# and writes no output (no packing, no temp file); with --event-log the
# failure is logged with its status.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
SIM=$(cd "$BUILD/bin" && pwd)/jam_simulate
TINY=$(pwd)/pipeline/scenes/tiny.scene
scratch simulate_errors
mkdir -p "$root/out" "$root/in"
# expect NAME CODE MESSAGE ARGS...: exit CODE, MESSAGE on stderr, $root/out empty
expect() {
  local name=$1 code=$2 msg=$3; shift 3
  "$SIM" "$@" > "$root/stdout" 2> "$root/stderr"; local rc=$?
  check "$name: exit $code" "[ $rc -eq $code ] || { echo \"  got $rc: \$(head -3 $root/stderr)\"; false; }"
  check "$name: message" "grep -qF -- \"$msg\" \"$root/stderr\" || { echo \"  stderr: \$(head -3 $root/stderr)\"; false; }"
  check "$name: nothing written" "[ -z \"\$(ls -A $root/out)\" ] && [ ! -s $root/stdout ]"
  rm -rf "$root/out"/* "$root/out"/.[!.]* 2>/dev/null
}
scene() { printf "$2" > "$root/in/$1.scene"; }
OUT="$root/out/p.h5"
run=(--mu 0.1 --p 1e-3 --realization 0 -o "$OUT" --quiet)

scene unknown 'n = 64\nhold_stepz = 100\n'
expect "unknown scene key" 3 "unknown.scene:2: unknown key 'hold_stepz'" --scene "$root/in/unknown.scene" "${run[@]}"
scene malformed 'n = 64\n\nhold_steps 100\n'
expect "malformed line" 3 "malformed.scene:3: expected 'key = value'" --scene "$root/in/malformed.scene" "${run[@]}"
scene range 'n = 64\ndt_fraction = 0.5\n'
expect "out-of-range value" 3 "range.scene:2: key 'dt_fraction': 0.5 is out of range" --scene "$root/in/range.scene" "${run[@]}"
scene notint 'n = 64.5\n'
expect "non-integer count" 3 "is not an integer" --scene "$root/in/notint.scene" "${run[@]}"
scene empty ''
expect "empty scene file" 3 "empty.scene: no 'key = value' line (the file is empty or only comments)" --scene "$root/in/empty.scene" "${run[@]}"
scene comments '# only a comment\n\n   # n = 64\n'
expect "scene of comments only" 3 "comments.scene: no 'key = value' line" --scene "$root/in/comments.scene" "${run[@]}"
scene twice 'n = 64\nhold_steps = 500\nn = 65\n'
expect "key given twice" 3 "twice.scene:3: key 'n' given twice (first on line 1)" --scene "$root/in/twice.scene" "${run[@]}"
scene enum 'normal_law = hooke\n'
expect "unknown enum value" 3 "'hooke' is not one of: hertz linear" --scene "$root/in/enum.scene" "${run[@]}"
scene nodamp 'n = 64\ndamp_initial = 0\ndamp_final = 0\n'
expect "all damping zero" 3 "all damping is zero" --scene "$root/in/nodamp.scene" "${run[@]}"
scene badov 'n = 64\noverride 0.1 1e-3 n = 0\n'
expect "bad override (not our point)" 3 "badov.scene:2:" --scene "$root/in/badov.scene" --mu 1 --p 1e-4 -o "$OUT" --quiet
expect "missing scene file" 4 "cannot open scene file" --scene "$root/in/none.scene" "${run[@]}"
# every number on the command line: the strict parser and the scene table's
# ranges (mu >= 0, p in [1e-12, 1], a realization an integer in [0, 9999],
# steps an integer >= 1); exit 3 naming the option and the value
expect "--mu negative" 3 "--mu '-0.5': not a number in [0," --scene "$TINY" --mu -0.5 --p 1e-3 -o "$OUT" --quiet
expect "--mu not a number" 3 "--mu 'abc': not a number" --scene "$TINY" --mu abc --p 1e-3 -o "$OUT" --quiet
expect "--mu trailing junk" 3 "--mu '0.1x'" --scene "$TINY" --mu 0.1x --p 1e-3 -o "$OUT" --quiet
expect "--mu nan" 3 "--mu 'nan'" --scene "$TINY" --mu nan --p 1e-3 -o "$OUT" --quiet
expect "--mu inf" 3 "--mu 'inf'" --scene "$TINY" --mu inf --p 1e-3 -o "$OUT" --quiet
expect "--mu empty" 3 "--mu ''" --scene "$TINY" --mu '' --p 1e-3 -o "$OUT" --quiet
expect "--p 0" 3 "--p '0': not a number in [1e-12, 1]" --scene "$TINY" --mu 0.1 --p 0 -o "$OUT" --quiet
expect "--p negative" 3 "--p '-1e-3'" --scene "$TINY" --mu 0.1 --p -1e-3 -o "$OUT" --quiet
expect "--p above the range" 3 "--p '2'" --scene "$TINY" --mu 0.1 --p 2 -o "$OUT" --quiet
expect "--p not a number" 3 "--p '1e-3x': not a number" --scene "$TINY" --mu 0.1 --p 1e-3x -o "$OUT" --quiet
expect "--realization not a number" 3 "--realization 'abc': not an integer in [0, 9999]" --scene "$TINY" --mu 0.1 --p 1e-3 --realization abc -o "$OUT" --quiet
expect "--realization negative" 3 "--realization '-1'" --scene "$TINY" --mu 0.1 --p 1e-3 --realization -1 -o "$OUT" --quiet
expect "--realization fractional" 3 "--realization '1.5'" --scene "$TINY" --mu 0.1 --p 1e-3 --realization 1.5 -o "$OUT" --quiet
expect "--realization too large" 3 "--realization '10000'" --scene "$TINY" --mu 0.1 --p 1e-3 --realization 10000 -o "$OUT" --quiet
expect "--realization overflow" 3 "--realization '99999999999999999999'" --scene "$TINY" --mu 0.1 --p 1e-3 --realization 99999999999999999999 -o "$OUT" --quiet
scene two 'n = 2\n'
expect "n too small for the box" 3 "too small for its box" --scene "$root/in/two.scene" "${run[@]}"

# --from inputs
printf '# L = 10\n1.0 1.0 0.5\n3.0 3.0 0.5\n5.0 5.0\n' > "$root/in/cut.txt"
expect "--from truncated text line" 3 "cut.txt:4: expected 'x y radius'" --scene "$TINY" --from "$root/in/cut.txt" --evaluate -o "$OUT"
printf '1.0 1.0 0.5\n3.0 3.0 0.5\n' > "$root/in/nobox.txt"
expect "--from without box header" 3 "no '# ... L = <box>' header" --scene "$TINY" --from "$root/in/nobox.txt" --evaluate -o "$OUT"
printf '# L = 10\n1.0 1.0 -0.5\n3.0 3.0 0.5\n' > "$root/in/negr.txt"
expect "--from negative radius" 3 "radius > 0" --scene "$TINY" --from "$root/in/negr.txt" --evaluate -o "$OUT"
expect "--from missing file" 4 "cannot open" --scene "$TINY" --from "$root/in/none.txt" --evaluate -o "$OUT"
expect "--from missing .h5" 4 "cannot read file" --scene "$TINY" --from "$root/in/none.h5" --evaluate -o "$OUT"
printf '# L = 10\n1.0 1.0 0.5\n3.0 3.0 0.5\n' > "$root/in/ok.txt"
printf '0 0\n' > "$root/in/short.vel"
expect "--from with --steps 0" 3 "--steps '0': not an integer in [1," --scene "$TINY" --from "$root/in/ok.txt" --steps 0 -o "$OUT"
expect "--from with --steps 10x" 3 "--steps '10x'" --scene "$TINY" --from "$root/in/ok.txt" --steps 10x -o "$OUT"
expect "--from with --steps -5" 3 "--steps '-5'" --scene "$TINY" --from "$root/in/ok.txt" --steps -5 -o "$OUT"
expect "--from with --mu -1" 3 "--mu '-1'" --scene "$TINY" --from "$root/in/ok.txt" --evaluate --mu -1 -o "$OUT"
expect "--vel with too few lines" 3 "1 velocities for 2 grains" --scene "$TINY" --from "$root/in/ok.txt" --vel "$root/in/short.vel" --steps 5 -o "$OUT"
# a real packing, cut in half
"$SIM" --scene "$TINY" --mu 0.01 --p 1e-3 --realization 0 -o "$root/in/full.h5" --quiet
check "a packing to cut" '[ -s "$root/in/full.h5" ]'
head -c $(( $(stat -c %s "$root/in/full.h5") / 2 )) "$root/in/full.h5" > "$root/in/half.h5"
expect "--from truncated .h5" 3 "half.h5: not an HDF5 file, or truncated/corrupt" --scene "$TINY" --from "$root/in/half.h5" --evaluate -o "$OUT"
cp "$TINY" "$root/in/notpacking.h5.txt"; cp "$root/in/ok.txt" "$root/in/text.h5"
expect "--from text named .h5" 3 "not an HDF5 file" --scene "$TINY" --from "$root/in/text.h5" --evaluate -o "$OUT"
# the whole packing file still evaluates
"$SIM" --scene "$TINY" --from "$root/in/full.h5" --evaluate -o "$root/in/eval.h5" --quiet
check "--from a packing file evaluates (exit 0)" '[ $? -eq 0 ] && [ -s "$root/in/eval.h5" ]'

# usage errors: exit 2, usage on stderr
expect "no -o" 2 "usage:" --scene "$TINY" --mu 0.1 --p 1e-3
expect "no --scene" 2 "usage:" --mu 0.1 --p 1e-3 -o "$OUT"
expect "no --mu" 2 "usage:" --scene "$TINY" --p 1e-3 -o "$OUT"
expect "no --p" 2 "usage:" --scene "$TINY" --mu 0.1 -o "$OUT"
expect "--from without --steps or --evaluate" 2 "usage:" --scene "$TINY" --from "$root/in/ok.txt" -o "$OUT"
expect "stray argument" 2 "usage:" --scene "$TINY" --mu 0.1 --p 1e-3 -o "$OUT" extra
expect "unknown option" 2 "usage:" --scene "$TINY" --mu 0.1 --p 1e-3 -o "$OUT" --frobnicate

# the failure goes to the event log with its status
"$SIM" --scene "$root/in/unknown.scene" "${run[@]}" --event-log "$root/ev.jsonl" 2> /dev/null
check "event log: failure with status bad-input" \
  'grep "\"event\":\"failure\"" "$root/ev.jsonl" | grep -q "\"status\":\"bad-input\""'
check "event log: message names the key" 'grep -q "hold_stepz" "$root/ev.jsonl"'
# an output directory that does not exist: I/O error, nothing left behind
"$SIM" --scene "$TINY" "${run[@]:0:6}" -o "$root/nodir/p.h5" --quiet 2> "$root/stderr"
check "output into a missing directory: exit 4" '[ $? -eq 4 ] && [ ! -e "$root/nodir" ]'
# --help and --help-scene exit 0
"$SIM" --help > "$root/h.txt"; check "--help: exit 0, usage on stdout" '[ $? -eq 0 ] && grep -q "^usage:" "$root/h.txt"'
"$SIM" --help-scene > "$root/hs.txt"; check "--help-scene lists the keys" '[ $? -eq 0 ] && grep -q " hold_steps " "$root/hs.txt" && grep -q " damp_contact " "$root/hs.txt"'

finish simulate_errors
