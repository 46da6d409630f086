#!/usr/bin/env bash
# ledger.sh — the results ledger (pipeline/ledger.mk, FORMATS.md 10) on the
# tiny scene:
#  - exact merging: r00 made in one data folder (recorded by `make ledger`),
#    r01 in another (appended as each packing is extracted); a fresh data
#    folder then makes every table and figure from the ledger, simulating
#    nothing and saying so, byte for byte those of one run of both, and the
#    C(m) tables of every point and the Fig. 2a samples too; the restored
#    statistics tables are jam_extract's byte for byte (the counting-rule
#    columns, the '# jump: nan:' lines), the restored files hold the same
#    scalars and diagnostics; `make status` counts the records as done and
#    `make plan` plans from them (each packing once);
#  - with part of the data local, only what neither has is simulated, and
#    the tables are again the same;
#  - the gate: code the head does not admit may not add a record (exit 1,
#    naming check-results), though it may re-extract one the ledger has; `make check-results` re-simulates a sample and the
#    costliest packing, finds them the same and admits the code; a record
#    that differs from its re-simulation is named and refused;
#  - make publish from the ledger simulates nothing and keeps the ledger;
#    with REALIZATIONS=k its checksum list is that of the k realizations;
#  - a damaged record (checksum), a duplicated one and a malformed block are
#    errors that name the record; nothing is restored then;
#  - the committed ledger is read with the committed scene file only.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch ledger
mk_scene=tiny
L=$root/ledger
same_outputs() {   # same_outputs DIR_A DIR_B: every table and figure
  local f
  for f in points.tsv realizations.tsv zero.tsv zero_all.tsv zero_p5e-4.tsv muscale.tsv \
           muscale_all.tsv muscale_p5e-4.tsv figures/fig1.pdf figures/fig1.png figures/fig2.pdf \
           figures/fig2.png figures/fig3.pdf figures/fig3.png figures/fig4.pdf figures/fig4.png; do
    cmp -s "$1/tiny/$f" "$2/tiny/$f" || { echo "  differs: $f"; return 1; }
  done
}

mk -j2 DATA="$root/one" LEDGER_DIR= figures tables > "$root/one.log" 2>&1
check "one run of both realizations (no ledger)" '[ $? -eq 0 ] || { tail -5 "$root/one.log"; false; }'

mk -j2 DATA="$root/a" LEDGER_DIR="$L" REALIZATIONS=1 tables > "$root/a.log" 2>&1 &&
  mk DATA="$root/a" LEDGER_DIR="$L" ledger > "$root/a_ledger.log" 2>&1
check "r00 in data folder a, recorded by make ledger" \
  '[ $? -eq 0 ] && grep -q "the 12 local packings are recorded" "$root/a_ledger.log"'
check "...the ledger's head admits this code, its block holds 12 records" \
  '[ "$(grep -c "^admit" "$L/LEDGER")" -eq 1 ] && [ "$(grep -vc "^#" "$L/r00.tsv")" -eq 13 ]'
targets=$(cd "$root/one" && find tiny -name r01.stats.h5 | sort | sed "s|^|$root/b/|")
# shellcheck disable=SC2086
mk -j2 DATA="$root/b" LEDGER_DIR="$L" $targets > "$root/b.log" 2>&1
check "r01 in data folder b, each appended as it is extracted" \
  '[ $? -eq 0 ] && [ "$(grep -vc "^#" "$L/r01.tsv")" -eq 13 ] && [ -z "$(find "$root/b" -name "r00*")" ]'

mk -j2 DATA="$root/c" LEDGER_DIR="$L" figures tables > "$root/c.log" 2>&1
check "a fresh data folder: tables and figures from the ledger" '[ $? -eq 0 ] || { tail -5 "$root/c.log"; false; }'
check "...simulating nothing, and saying so" \
  'grep -q "24 packings from the ledger, 0 simulated, 0 local" "$root/c.log" && [ -z "$(find "$root/c" -name "r0?.h5")" ]'
check "...every table and figure the same bytes as one run of both" 'same_outputs "$root/one" "$root/c"'
check "...the C(m) table of every point too" \
  '( for d in "$root"/one/tiny/points/*/*; do cmp -s "$d/cm.tsv" "${d/\/one\//\/c\/}/cm.tsv" || exit 1; done )'
check "...and the Fig. 2a samples (mu = 0.001, 1 at p = 1e-4)" \
  '( for m in 0.001 1; do cmp -s "$root/one/tiny/points/mu_$m/p_1e-4/scatter.tsv" "$root/c/tiny/points/mu_$m/p_1e-4/scatter.tsv" || exit 1; done )'
mk DATA="$root/c" LEDGER_DIR="$L" figures tables > "$root/c2.log" 2>&1
check "...a rerun with nothing to do prints nothing" '[ ! -s "$root/c2.log" ]'
mk DATA="$root/c" LEDGER_DIR="$L" status > "$root/status.log" 2>&1
check "make status counts the records as done" 'grep -q "^packings: 24 done of 24 (24 from the ledger)" "$root/status.log"'
mk DATA="$root/plan" LEDGER_DIR="$L" plan > "$root/plan.log" 2>&1
check "make plan in a folder with nothing local plans from the records, each once" \
  'grep -q "^model: 24 finished packings in the logs" "$root/plan.log"'
mk DATA="$root/a" LEDGER_DIR="$L" plan > "$root/plan2.log" 2>&1
check "...and where r00 is local too (its own log holds 12), still each once" \
  'grep -q "^model: 24 finished packings in the logs" "$root/plan2.log"'

# make publish from the ledger (in the results folder, as results/<scene>/ledger).
mkdir -p "$root/res" && cp -r "$L" "$root/res/ledger"
ALLOW_DIRTY=1 mk -j2 DATA="$root/p" LEDGER_DIR="$root/res/ledger" RESULTS_DIR="$root/res" publish > "$root/publish.log" 2>&1
check "make publish from the ledger simulates nothing" \
  '[ $? -eq 0 ] && [ -z "$(find "$root/p" -name "r0?.h5")" ] || { tail -3 "$root/publish.log"; false; }'
check "...keeps the ledger in the results folder, unchanged" 'diff -r "$L" "$root/res/ledger"'
check "...its checksum list is the records' (24, content checksums)" \
  '[ "$(grep -vc "^#" "$root/res/packings.sha256")" -eq 24 ] &&
   [ "$(grep -v "^#" "$root/res/packings.sha256" | cut -f1 | sort)" = "$(grep -v "^#" "$L"/r0?.tsv | grep -v "^[^:]*:path" | cut -f2 | sort)" ]'
check "...and its cost the records' (24 packings)" 'grep -q "^actual: 24 of 24 packings finished" "$root/res/cost.txt"'
ALLOW_DIRTY=1 mk -j2 DATA="$root/p" LEDGER_DIR="$root/res/ledger" REALIZATIONS=1 RESULTS_DIR="$root/res1" publish > "$root/publish1.log" 2>&1
check "REALIZATIONS=1: the checksum list is that of r00 only, the tables' 12 packings" \
  '[ $? -eq 0 ] && [ "$(grep -vc "^#" "$root/res1/packings.sha256")" -eq 12 ] &&
   [ "$(grep -v "^#" "$root/res1/packings.sha256" | cut -f4 | grep -vc "/r00.h5$")" -eq 0 ] &&
   grep -q "^packings: 12," "$root/res1/PROVENANCE" || { tail -3 "$root/publish1.log"; false; }'

# Part local: the ledger holds r00 only, the data folder one r01 packing.
L2=$root/ledger2
mkdir -p "$L2" && cp "$L/LEDGER" "$L/r00.tsv" "$L2/"
# (the packing copied after its point's stamp is made: an older one is remade)
mk DATA="$root/e" LEDGER_DIR="$L2" "$root/e/tiny/grid.mk" > /dev/null 2>&1
cp "$root/one/tiny/points/mu_0.1/p_1e-3/r01.h5" "$root/e/tiny/points/mu_0.1/p_1e-3/"
mk -j2 DATA="$root/e" LEDGER_DIR="$L2" figures tables > "$root/e.log" 2>&1
check "part local: only what neither has is simulated" \
  '[ $? -eq 0 ] && grep -q "12 packings from the ledger, 11 simulated, 1 local" "$root/e.log" &&
   [ "$(grep -c "^\[.*\] simulate" "$root/e.log")" -eq 11 ]'
check "...the same bytes again" 'same_outputs "$root/one" "$root/e"'
check "...and the 12 packings it made (or had) appended to the ledger" '[ "$(grep -vc "^#" "$L2/r01.tsv")" -eq 13 ]'

# The gate: a head that admits other code only.
L3=$root/ledger3
cp -r "$L" "$L3"
sed -i 's/^admit\tsrc-[0-9a-f]*/admit\tsrc-000000000000/' "$L3/LEDGER"
rm "$root/b/tiny/points/mu_10/p_1e-3/r01.stats.h5"
mk DATA="$root/b" LEDGER_DIR="$L3" "$root/b/tiny/points/mu_10/p_1e-3/r01.stats.h5" > "$root/gate.log" 2>&1
check "other code may extract a packing the ledger has (the same record: nothing added)" \
  '[ $? -eq 0 ] && [ "$(grep -vc "^#" "$L3/r01.tsv")" -eq 13 ] || { tail -3 "$root/gate.log"; false; }'
sed -i '/^points\/mu_10\/p_1e-3\/r01.h5/d' "$L3/r01.tsv"
rm "$root/b/tiny/points/mu_10/p_1e-3/r01.stats.h5"
mk DATA="$root/b" LEDGER_DIR="$L3" "$root/b/tiny/points/mu_10/p_1e-3/r01.stats.h5" > "$root/gate.log" 2>&1
check "...but not add a record (refused, naming check-results)" \
  '[ $? -ne 0 ] && grep -q "refused: .*does not admit code" "$root/gate.log" && grep -q "make check-results" "$root/gate.log"'
mk DATA="$root/f" LEDGER_DIR="$L3" CHECK_COUNT=3 CHECK_SEED=7 check-results > "$root/check.log" 2>&1
check "make check-results: 3 at random and the costliest re-simulated, all the same" \
  '[ $? -eq 0 ] && grep -q "^check-results: 4 packings re-simulated, all the same" "$root/check.log"'
check "...the sample is seeded (the same choice again)" \
  '[ "$("$BUILD/bin/jam_ledger" sample "$L3" --count 3 --seed 7)" = "$("$BUILD/bin/jam_ledger" sample "$L3" --count 3 --seed 7)" ]'
check "...and this code is admitted" 'grep -q "^admit.*check-results: 4 re-simulated packings" "$L3/LEDGER"'
# Again, with the sample still in the check's folder: simulated again (not
# taken as up to date), and one admit line more, not one per restart of make
# (the planning dry run runs a recipe that names \$(MAKE)).
n_admit=$(grep -c "^admit" "$L3/LEDGER")
mk DATA="$root/f" LEDGER_DIR="$L3" CHECK_COUNT=3 CHECK_SEED=7 check-results > "$root/check_again.log" 2>&1
check "a second make check-results simulates the sample again and admits once" \
  '[ $? -eq 0 ] && [ "$(grep -c "simulate mu=" "$root/check_again.log")" -eq 4 ] &&
   [ "$(grep -c "^admit" "$L3/LEDGER")" -eq $((n_admit + 1)) ] || { tail -3 "$root/check_again.log"; false; }'
mk DATA="$root/b" LEDGER_DIR="$L3" "$root/b/tiny/points/mu_10/p_1e-3/r01.stats.h5" > "$root/gate2.log" 2>&1
check "...which may then append" '[ $? -eq 0 ] && [ "$(grep -vc "^#" "$L3/r01.tsv")" -eq 13 ] || { tail -3 "$root/gate2.log"; false; }'

# A record that is not what its packing gives (a well-formed row, checksum
# and all, with another content checksum) is named by check-results.
L4=$root/ledger4 pk=points/mu_0.1/p_1e-3/r00.h5
"$BUILD/bin/jam_ledger" append "$L4" --scene tiny --simulator x --path "$pk" \
  --stats "$root/a/tiny/${pk%.h5}.stats.h5" --tsv "$root/a/tiny/${pk%.h5}.stats.tsv" \
  --packing "$root/a/tiny/$pk" --content "$(printf '0%.0s' {1..64})" --stamp \
  "$(sha256sum < "$root/a/tiny/points/mu_0.1/p_1e-3/stamp.txt" | cut -c1-16)"
mk DATA="$root/g" LEDGER_DIR="$L4" check-results > "$root/check4.log" 2>&1
check "check-results names the first packing that differs and admits nothing" \
  '[ $? -ne 0 ] && grep -q "first packing that differs: $pk" "$root/check4.log" &&
   grep -q "packing content 0000000000000000... differs" "$root/check4.log" && [ "$(grep -c "^admit" "$L4/LEDGER")" -eq 1 ]'

# Damaged, duplicated, malformed: errors that name the record.
L5=$root/ledger5
cp -r "$L" "$L5"
sed -i '/^points\/mu_0.1\/p_1e-3\/r00.h5/s/\t64\t/\t65\t/' "$L5/r00.tsv"
mk DATA="$root/h" LEDGER_DIR="$L5" tables > "$root/bad.log" 2>&1
check "a record edited by hand: its checksum disagrees, named, nothing restored" \
  '[ $? -ne 0 ] && grep -q "r00.tsv:[0-9]*: record points/mu_0.1/p_1e-3/r00.h5: its checksum .* disagrees" "$root/bad.log" &&
   [ -z "$(find "$root/h" -name "*.stats.*")" ]'
cp "$L/r00.tsv" "$L5/r00.tsv" && grep "^points/mu_1/p_1e-3/r00.h5" "$L/r00.tsv" >> "$L5/r00.tsv"
mk DATA="$root/h" LEDGER_DIR="$L5" tables > "$root/dup.log" 2>&1
check "a record twice: named as duplicated, with the line of the first" \
  '[ $? -ne 0 ] && grep -q "record points/mu_1/p_1e-3/r00.h5: also on line [0-9]* (duplicated)" "$root/dup.log"'
grep "^points/mu_1/p_1e-3/r00.h5" "$L/r00.tsv" > "$L5/r01.tsv.row"
{ grep "^#" "$L/r01.tsv"; grep -v "^#" "$L/r01.tsv" | head -1; cat "$L5/r01.tsv.row"; } > "$L5/r01.tsv"
cp "$L/r00.tsv" "$L5/r00.tsv"
mk DATA="$root/h" LEDGER_DIR="$L5" tables > "$root/block.log" 2>&1
check "a record in another realization's block: named" \
  '[ $? -ne 0 ] && grep -q "r01.tsv:[0-9]*: record points/mu_1/p_1e-3/r00.h5: not of realization 1" "$root/block.log"'
printf 'path\tcontent_sha256\n' > "$L5/r01.tsv"
mk DATA="$root/h" LEDGER_DIR="$L5" tables > "$root/hdr.log" 2>&1
check "a block of other columns: named, with the column it lacks" \
  '[ $? -ne 0 ] && grep -q "r01.tsv:1: header: no column .stamp." "$root/hdr.log"'
# jam_ledger's bad input: a clear message, the documented exit, nothing written.
J=$BUILD/bin/jam_ledger O=$root/out
mkdir -p "$O"
stamp=$(sha256sum < "$root/a/tiny/points/mu_0.1/p_1e-3/stamp.txt" | cut -c1-16)
"$J" restore "$L" --path points/mu_0.1/p_1e-3/r05.h5 --stamp "$stamp" -o "$O/s.h5" --tsv "$O/s.tsv" 2> "$root/err"
check "restore of a packing the ledger lacks: exit 3, named, nothing written" \
  '[ $? -eq 3 ] && grep -q "r05.tsv: no record of points/mu_0.1/p_1e-3/r05.h5" "$root/err" && [ -z "$(ls -A "$O")" ]'
"$J" restore "$L" --path "$pk" --stamp 0000000000000000 -o "$O/s.h5" --tsv "$O/s.tsv" 2> "$root/err"
check "restore at a changed point stamp: exit 3 (the scene changed there), nothing written" \
  '[ $? -eq 3 ] && grep -q "record $pk: made at point stamp $stamp, the point.s stamp is now 0000000000000000" "$root/err" &&
   [ -z "$(ls -A "$O")" ]'
"$J" restore "$L" --path "$pk" --stamp "$stamp" -o "$O/no/s.h5" --tsv "$O/s.tsv" 2> "$root/err"
check "restore into a folder that is not there: exit 4, the table not left behind" \
  '[ $? -eq 4 ] && [ -z "$(ls -A "$O")" ]'
check "the statistics tables restored by make: those jam_extract wrote, byte for byte" \
  '( for f in "$root"/one/tiny/points/*/*/r0?.stats.tsv; do cmp -s "$f" "${f/\/one\//\/c\/}" || exit 1; done )'
check "...with the counting-rule columns and the jump's reasons ('# jump: nan:' lines)" \
  '[ -z "$(grep -L "	N_m_3e-2	n_m_e1e-8	.*	n_m_e3e-2	n_m_jump	jump\$" "$root"/c/tiny/points/*/*/r0?.stats.tsv)" ] &&
   [ "$(cat "$root"/c/tiny/points/*/*/r0?.stats.tsv | grep -c "^# jump: nan: ")" -gt 0 ]'
check "...which the ledger keeps by column name (s:, d:jump_reason)" \
  'grep -q "	s:N_m_3e-2	.*	s:n_m_jump	s:jump	.*	d:jump_reason	m_count	scatter	check\$" "$L/r00.tsv"'
h5body() { h5dump -g /scalars -g /diagnostics "$1" | tail -n +2; }
check "...and the statistics files restored: jam_extract's scalars and diagnostics (jump_reason too)" \
  '( for f in "$root"/one/tiny/points/*/*/r0?.stats.h5; do
       diff <(h5body "$f") <(h5body "${f/\/one\//\/c\/}") > /dev/null || exit 1; done ) &&
   h5body "$root/c/tiny/points/mu_1000/p_1e-3/r00.stats.h5" | grep -q "jump_reason"'
rm -f "$O"/*
# The committed ledger goes with the committed scene file only: the paper
# scene's records count as done with pipeline/scenes/paper.scene, and not
# with a copy of it kept elsewhere (a substitute scene: the ledger is off).
mkdir -p "$root/sub" && cp "$here/../../pipeline/scenes/paper.scene" "$root/sub/"
mk SCENE=paper DATA="$root/sp1" status > "$root/sp1.log" 2>&1
mk SCENE=paper SCENE_FILE="$root/sub/paper.scene" DATA="$root/sp2" status > "$root/sp2.log" 2>&1
check "the scene's own file reads its committed ledger; a substitute scene file does not" \
  'grep -Eq "packings done \([1-9][0-9]* from the ledger\)" "$root/sp1.log" &&
   grep -q " 0 of [0-9]* packings done" "$root/sp2.log" && ! grep -q "from the ledger" "$root/sp2.log"'
"$J" sample "$L" --count x 2> "$root/err"
check "sample --count x: exit 3, the option named" '[ $? -eq 3 ] && grep -q -- "--count .x." "$root/err"'
"$J" restore "$L" --path r00.h5 --stamp 1 -o "$O/s.h5" --tsv "$O/s.tsv" 2> "$root/err"
check "a path that is not points/mu_*/p_*/rNN.h5: usage, exit 2" '[ $? -eq 2 ] && grep -q "must be points/mu_" "$root/err"'
"$J" frobnicate "$L" 2> "$root/err"
check "an unknown command: exit 2" '[ $? -eq 2 ]'
finish ledger
