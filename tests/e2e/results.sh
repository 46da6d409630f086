#!/usr/bin/env bash
# results.sh — publishing a scene's results and checking a rerun against
# them (pipeline/results.mk), on the tiny scene:
#  - `make publish` puts the tables, Figs. 1-4, the verdict table and the
#    checksum list into RESULTS_DIR, with a PROVENANCE naming the code, and
#    the run's cost per point next to the plan's prediction (cost.tsv: every
#    packing counted once; the prediction is from the scene's own log, and
#    PROVENANCE says so, whatever other scene's log DATA holds; `make plan`
#    reads the scene's own log beside the others');
#  - the list's content checksum is that of jam_packing_content's text, and
#    that text holds every field of the packing and not its code version;
#  - `make check-results` passes on the run that was published; a deleted
#    packing is simulated again and is the same, bit for bit; with one
#    published checksum altered it fails (exit non-zero), naming that packing;
#  - CHECK_ONLY restricts it to the packings that match, and one that
#    matches none is refused with a message;
#  - REALIZATIONS=1 (the first realization of a long run) simulates only
#    r00, and its tables, in first1/, hold one realization per point;
#    REALIZATIONS beyond the scene's is refused.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch results
mk_scene=tiny mk_data=$root/w
# Whether this work tree is clean is not what is tested here (a work tree
# with uncommitted changes: tests/e2e/publish_study.sh).
export ALLOW_DIRTY=1
mk_res() { mk RESULTS_DIR="$root/res" "$@"; }   # publishes to, and checks, $root/res
col_sum() { awk -F'\t' -v c="$2" '!/^#/ && !h { for (i = 1; i <= NF; i++) k[$i] = i; h = 1; next }
                                    !/^#/ { s += $k[c]; n++ } END { print n, s }' "$1"; }
res=$root/res sums=$root/res/packings.sha256

mk -j2 REALIZATIONS=1 RESULTS_DIR="$root/res1" publish > "$root/first1.log" 2>&1
check "make publish REALIZATIONS=1 succeeds" '[ $? -eq 0 ] || { tail -20 "$root/first1.log"; false; }'
check "...simulating r00 only" \
  '[ -z "$(find "$root/w" -name "r01*")" ] && [ "$(find "$root/w" -name "r00.h5" | wc -l)" -eq 12 ]'
check "...its tables in first1/, one realization per point" \
  '[ -s "$root/w/tiny/first1/points.tsv" ] && [ "$(col_sum "$root/res1/points.tsv" n_real)" = "12 12" ]'
check "...and PROVENANCE says so" 'grep -q "^scene: tiny, 1 realizations per point" "$root/res1/PROVENANCE"'
mk_res REALIZATIONS=3 tables > "$root/first3.log" 2>&1; rc=$?
check "REALIZATIONS=3 on a 2-realization scene is refused (exit $rc)" \
  '[ $rc -ne 0 ] && grep -q "REALIZATIONS=3: not a number of realizations from 1 to 2" "$root/first3.log"'

mk_res -j2 publish > "$root/publish.log" 2>&1
check "make publish on the tiny scene succeeds" '[ $? -eq 0 ] || { tail -20 "$root/publish.log"; false; }'
for f in points.tsv realizations.tsv zero.tsv muscale.tsv verify.tsv verify.txt PROVENANCE cost.tsv cost.txt \
         figures/fig1.png figures/fig2.pdf figures/fig3.png figures/fig4.pdf; do
  check "published: $f" '[ -s "$res/$f" ]'
done
check "the list has one row per packing (6 mu x 2 p x 2 realizations)" \
  '[ "$(grep -vc "^#" "$sums")" -eq 24 ]'
check "verify.txt is the verdict table (its last line counts the verdicts)" \
  'tail -1 "$res/verify.txt" | grep -q "^verify: [0-9]* passed"'
check "cost.tsv: 12 points, 24 packings done" '[ "$(col_sum "$res/cost.tsv" done)" = "12 24" ]'
check "cost.txt: the actual line counts them" 'grep -q "^actual: 24 of 24 packings finished" "$res/cost.txt"'
check "PROVENANCE: the prediction's logs (the scene's own here)" \
  'grep -qx "cost predicted from: tiny/events.jsonl" "$res/PROVENANCE"'
# Another scene's log under DATA (here one with no packing in it) changes
# neither the published prediction (the scene's own log: the same bytes as on
# a fresh clone) nor what `make plan` reads of this scene's own packings.
mkdir -p "$root/w/other" && head -1 "$root/w/tiny/events.jsonl" > "$root/w/other/events.jsonl"
cp "$res/cost.tsv" "$root/cost.before" && rm -f "$root/w/tiny/cost.tsv"
mk_res -j2 publish > "$root/publish2.log" 2>&1
check "another scene's log under DATA: the published cost.tsv is the same bytes" \
  'cmp -s "$root/cost.before" "$res/cost.tsv" || { tail -5 "$root/publish2.log"; false; }'
check "...and PROVENANCE still names the scene's own log" \
  'grep -qx "cost predicted from: tiny/events.jsonl" "$res/PROVENANCE"'
mk plan > "$root/plan.log" 2>&1
check "...and make plan reads the scene's own log beside it (every point measured)" \
  'grep -q "^12 of 12 points measured" "$root/plan.log" || { tail -3 "$root/plan.log"; false; }'
rm -r "$root/w/other"
check "no temporary left in the results" '! ls -a "$root" | grep -q "res\.\(new\|old\)"'
check "PROVENANCE: commit, work tree, compiler, HDF5, GSL, gnuplot, glibc, CPU" \
  'for k in commit "work tree" compiler hdf5 gsl gnuplot glibc cpu; do grep -q "^$k: ." "$res/PROVENANCE" || exit 1; done'
check "PROVENANCE: the HDF5 and GSL built against" \
  'grep -qx "hdf5: $(pkg-config --modversion hdf5)" "$res/PROVENANCE" && grep -qx "gsl: $(pkg-config --modversion gsl)" "$res/PROVENANCE"'
# Every run's first record in the event log is its environment.
check "the event log: each run begins with its environment record" \
  'awk '"'"'match($0, /"run":"[^"]*"/) { r = substr($0, RSTART, RLENGTH)
       if (!(r in seen)) { seen[r] = 1; n++; if ($0 !~ /"event":"environment"/) bad++ } }
       END { exit !(n >= 2 && !bad) }'"'"' "$root/w/tiny/events.jsonl"'
check "...naming compiler, libraries, CPU and work tree" \
  'grep -m1 "\"event\":\"environment\"" "$root/w/tiny/events.jsonl" |
     grep -E "\"compiler\":\"[^\"]+\".*\"hdf5\":\"1\..*\"gsl\":.*\"gnuplot\":.*\"glibc\":.*\"cpu\":.*\"tree\":\"(clean|uncommitted)" > /dev/null'

# The content text is blind to provenance.
pk=$root/w/tiny/points/mu_0.1/p_1e-3/r00.h5
"$BUILD/bin/jam_packing_content" "$pk" > "$root/a.txt"
check "the content text names its format and holds every field" \
  'head -1 "$root/a.txt" | grep -qx "jam-packing-content 1" && grep -c "^\(x\|y\|r\|fn\|ft\|ci\|cj\) " "$root/a.txt" | grep -qx 7'
check "the content text has no code version in it" \
  '! grep -q "$("$BUILD/bin/jam_packing_content" --meta code_version "$pk")" "$root/a.txt"'
"$BUILD/bin/jam_packing_content" --meta no_such_key "$pk" > /dev/null 2> "$root/meta.err"; rc=$?
check "--meta of a missing parameter: exit 3, naming it (exit $rc)" '[ $rc -eq 3 ] && grep -q no_such_key "$root/meta.err"'

mk_res check-results > "$root/check1.log" 2>&1; rc=$?
check "check-results on the published run passes (exit $rc)" \
  '[ $rc -eq 0 ] && grep -q "24 the same (24 byte for byte" "$root/check1.log"'

rm -f "$root/w/tiny/points/mu_0.1/p_1e-4/r01.h5"
mk_res CHECK_ONLY='mu_0\.1/' check-results > "$root/check2.log" 2>&1; rc=$?
check "a deleted packing is simulated again and is the same (exit $rc)" \
  '[ $rc -eq 0 ] && grep -q "simulate mu=0.1 p=1e-4 r01" "$root/check2.log" && grep -q "4 packings .*4 the same" "$root/check2.log"'

awk -F'\t' 'BEGIN { OFS = "\t" } $4 == "points/mu_1/p_1e-3/r00.h5" { $1 = "0" substr($1, 2) } { print }' \
  "$sums" > "$sums.x" && mv "$sums.x" "$sums"
mk_res check-results > "$root/check3.log" 2>&1; rc=$?
check "an altered checksum fails check-results (exit $rc)" '[ $rc -ne 0 ]'
check "...naming the packing that differs" \
  'grep -q "first packing that differs: points/mu_1/p_1e-3/r00.h5 (content)" "$root/check3.log"'
check "...and counting the others as the same" 'grep -q "23 the same" "$root/check3.log"'

mk_res CHECK_ONLY='mu_7/' check-results > "$root/check4.log" 2>&1; rc=$?
check "CHECK_ONLY matching no packing is refused (exit $rc)" \
  '[ $rc -ne 0 ] && grep -q "no packing of .* matches CHECK_ONLY" "$root/check4.log"'
RESULTS_DIR_MISSING=$root/none
mk RESULTS_DIR="$RESULTS_DIR_MISSING" check-results > "$root/check5.log" 2>&1; rc=$?
check "check-results without published results is refused (exit $rc)" \
  '[ $rc -ne 0 ] && grep -q "no .*none/packings.sha256" "$root/check5.log"'

finish results.sh
