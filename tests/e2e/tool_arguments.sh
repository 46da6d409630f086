#!/usr/bin/env bash
# tool_arguments.sh — every numeric option of jam_extract, jam_aggregate,
# jam_packing_tsv, jam_log and the point of `jam_scene stamp` goes through
# the strict parser and its range: a value that is not a number, has
# trailing junk, is not an integer where one is needed, or is out of range
# is bad input (exit 3), the message names the option (or the point) and
# the value, and nothing is written.  jam_simulate's are in
# simulate_errors.sh.  A scene file that is empty, only comments, or gives
# a key twice is refused by jam_scene and jam_plan naming the file (and the
# lines).  Good values still work (the last checks).
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
BIN=$(cd "$BUILD/bin" && pwd)
TINY=$(pwd)/pipeline/scenes/tiny.scene
scratch tool_arguments
mkdir -p "$root/in" "$root/out"
# refuse NAME MESSAGE TOOL ARGS...: exit 3, MESSAGE on stderr, $root/out empty
refuse() {
  local name=$1 msg=$2 tool=$3; shift 3
  "$BIN/$tool" "$@" > "$root/stdout" 2> "$root/stderr"; local rc=$?
  check "$tool $name: exit 3" "[ $rc -eq 3 ] || { echo \"  got $rc: \$(head -3 $root/stderr)\"; false; }"
  check "$tool $name: message" "grep -qF -- \"$msg\" \"$root/stderr\" || { echo \"  stderr: \$(head -3 $root/stderr)\"; false; }"
  check "$tool $name: nothing written" "[ -z \"\$(ls -A $root/out)\" ]"
  rm -rf "$root/out"/* 2>/dev/null
}

"$BIN/jam_simulate" --scene "$TINY" --mu 0.01 --p 1e-3 --realization 0 -o "$root/in/r00.h5" --quiet &&
  "$BIN/jam_extract" "$root/in/r00.h5" -o "$root/in/r00.stats.h5" 2> /dev/null
check "a packing and its statistics to work on" '[ -s "$root/in/r00.h5" ] && [ -s "$root/in/r00.stats.h5" ]'
PK=$root/in/r00.h5 ST=$root/in/r00.stats.h5 O=$root/out

x=(jam_extract "$PK" -o "$O/s.h5" --tsv "$O/s.tsv")
refuse "--realization abc" "--realization 'abc': not an integer" "${x[@]}" --realization abc
refuse "--realization -1" "--realization '-1'" "${x[@]}" --realization -1
refuse "--realization 2.5" "--realization '2.5'" "${x[@]}" --realization 2.5
refuse "--weak-cut -1" "--weak-cut '-1': not a number >= 0" "${x[@]}" --weak-cut -1
refuse "--weak-cut 1e-3x" "--weak-cut '1e-3x'" "${x[@]}" --weak-cut 1e-3x
refuse "--weak-cut nan" "--weak-cut 'nan'" "${x[@]}" --weak-cut nan
refuse "--zmin x" "--zmin 'x': not an integer in [0, 64]" "${x[@]}" --zmin x
refuse "--zmin 65" "--zmin '65'" "${x[@]}" --zmin 65
refuse "--zmin 2.0" "--zmin '2.0'" "${x[@]}" --zmin 2.0
refuse "--iso-tol -0.1" "--iso-tol '-0.1'" "${x[@]}" --iso-tol -0.1
refuse "--iso-tol inf" "--iso-tol 'inf'" "${x[@]}" --iso-tol inf

a=(jam_aggregate -o "$O/point.tsv" --cm "$O/cm.tsv" --scatter "$O/sc.tsv")
refuse "--bootstrap 0" "--bootstrap '0': not an integer in [1, 10000000]" "${a[@]}" --bootstrap 0 "$ST"
refuse "--bootstrap 1e3" "--bootstrap '1e3'" "${a[@]}" --bootstrap 1e3 "$ST"
refuse "--seed -1" "--seed '-1': not an integer >= 0" "${a[@]}" --seed -1 "$ST"
refuse "--seed 99999999999999999999" "--seed '99999999999999999999'" "${a[@]}" --seed 99999999999999999999 "$ST"
refuse "--bins 1" "--bins '1'" "${a[@]}" --bins 1 "$ST"
refuse "--bins 20x" "--bins '20x'" "${a[@]}" --bins 20x "$ST"
refuse "--scatter-max -5" "--scatter-max '-5'" "${a[@]}" --scatter-max -5 "$ST"

t=(jam_packing_tsv "$PK" --disks "$O/d.tsv" --contacts "$O/c.tsv")
refuse "--eps 0" "--eps '0': not a number in (0, 1)" "${t[@]}" --eps 0
refuse "--eps 1" "--eps '1'" "${t[@]}" --eps 1
refuse "--eps abc" "--eps 'abc'" "${t[@]}" --eps abc
refuse "--weak-cut -2" "--weak-cut '-2'" "${t[@]}" --weak-cut -2
refuse "--zmin -1" "--zmin '-1'" "${t[@]}" --zmin -1

refuse "status --expect -3" "--expect '-3': not an integer >= 0" jam_log status --events "$root/in/none.jsonl" --expect -3
refuse "status --expect ten" "--expect 'ten'" jam_log status --events "$root/in/none.jsonl" --expect ten

refuse "stamp mu -1" "point mu '-1': not a number in [0," jam_scene stamp "$TINY" -1 1e-3
refuse "stamp p 0" "point p '0': not a number in [1e-12, 1]" jam_scene stamp "$TINY" 0.01 0
refuse "stamp p abc" "point p 'abc'" jam_scene stamp "$TINY" 0.01 abc

# a scene file that is empty, or only comments, or gives a key twice: every
# tool that reads a scene refuses it naming the file (and both lines)
printf '' > "$root/in/empty.scene"
printf '# nothing here\n\n' > "$root/in/comments.scene"
printf 'n = 64\nmu_list = 0.1\np_list = 1e-3\nn = 65\n' > "$root/in/twice.scene"
for sc in empty comments; do
  f=$root/in/$sc.scene m="$sc.scene: no 'key = value' line (the file is empty or only comments)"
  refuse "check $sc scene" "$m" jam_scene check "$f"
  refuse "grid $sc scene" "$m" jam_scene grid "$f"
  refuse "stamp $sc scene" "$m" jam_scene stamp "$f" 0.1 1e-3
  refuse "$sc scene" "$m" jam_plan --scene "$f" --events "$root/in/none.jsonl"
done
refuse "check key twice" "twice.scene:4: key 'n' given twice (first on line 1)" jam_scene check "$root/in/twice.scene"
refuse "key twice" "twice.scene:4: key 'n' given twice (first on line 1)" jam_plan --scene "$root/in/twice.scene" --events "$root/in/none.jsonl"

# good values are taken
"$BIN/jam_extract" "$PK" -o "$O/s.h5" --realization 7 --weak-cut 2e-3 --zmin 3 --iso-tol 0.01 2> /dev/null
check "jam_extract takes good numbers" '[ $? -eq 0 ] && [ -s "$O/s.h5" ]'
"$BIN/jam_aggregate" -o "$O/point.tsv" --bootstrap 50 --seed 3 --bins 20 --scatter-max 10 "$ST" 2> /dev/null
check "jam_aggregate takes good numbers" '[ $? -eq 0 ] && grep -q "bootstrap: 50 " "$O/point.tsv"'
"$BIN/jam_packing_tsv" "$PK" --disks "$O/d.tsv" --contacts "$O/c.tsv" --eps 1e-4 --weak-cut 0 --zmin 2
check "jam_packing_tsv takes good numbers" '[ $? -eq 0 ] && [ -s "$O/c.tsv" ]'
"$BIN/jam_log" status --events "$root/in/none.jsonl" --expect 8 > "$root/stdout"
check "jam_log takes --expect 8" '[ $? -eq 0 ] && grep -q "of 8 packings" "$root/stdout"'
"$BIN/jam_scene" stamp "$TINY" 0.01 1e-3 > "$root/stdout"
check "jam_scene stamp takes a grid point" '[ $? -eq 0 ] && grep -q "^mu = 0.01" "$root/stdout"'

finish tool_arguments
