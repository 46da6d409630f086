#!/usr/bin/env bash
# verify.sh — jam_verify on synthetic tables (tests/e2e/lib/synth.sh): every
# path of the verdict rule (paper_targets/README.md) — pass, fail with a small
# and with a large error, unresolved, refused by the law, no data, no value
# where there are data — the marginal line per mu (rows without a value
# counted), the weighted mean over mu (rows left out named, below half
# unresolved), Student-t and Birge errors, other fit ranges shown, the
# summary line and the exit codes.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/lib/synth.sh"
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
V=$BUILD/bin/jam_verify
T=$root/paper_targets/targets.tsv
. "$here/lib/check.sh"
workdir verify
[ -x "$V" ] || { echo "FAIL $V not built"; exit 1; }

# run NAME WANT_RC ARGS...: run jam_verify, keep stdout in $tmp/NAME.out
run() {
    local name=$1 want=$2; shift 2
    "$V" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
    local rc=$?
    if [ "$rc" -eq "$want" ]; then ok "$name: exit $rc"
    else bad "$name: exit $rc, want $want"; cat "$tmp/$name.out" "$tmp/$name.err"; fi
}
# has NAME REGEX: the output of run NAME has a line matching REGEX
has() {
    if grep -Eq -- "$2" "$tmp/$1.out" "$tmp/$1.err"; then ok "$1: /$2/"
    else bad "$1: no line /$2/"; cat "$tmp/$1.out" "$tmp/$1.err"; fi
}
# verdict NAME TARGET VERDICT: the line of TARGET carries VERDICT
verdict() { has "$1" "^$2 +[^ ]+ ± [^ ]+ +(paper|ours) +.* $3 "; }
# setcol IN OUT COL VALUE [AWK-CONDITION]: set a column (on matching rows)
setcol() {
    awk -F'\t' -v col="$3" -v val="$4" 'BEGIN { OFS = "\t" } /^#/ { print; next }
        !h { for (i = 1; i <= NF; i++) if ($i == col) c = i; h = 1; print; next }
        { if ('"${5:-1}"') $c = val; print }' "$1" > "$2"
}

d=$tmp/pass; synth "$d"
ALL=(--points "$d/points.tsv" --zero "$d/zero.tsv" --muscale "$d/muscale.tsv")
# counted targets (the marginal line under the other counting rules is shown, not counted)
n=$(awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
               $c["counted"] == "yes" { k++ } END { print k }' "$T")
nall=$(grep -vc '^#' "$T"); nall=$((nall - 1))   # every target row

# 1. everything passes; the table goes to --tsv too
run pass 0 --targets "$T" "${ALL[@]}" --tsv "$tmp/verify.tsv"
has pass "^verify: $n passed, 0 failed, 0 unresolved, 0 not checked$"
for t in z00 phi00 zinf phiinf a b c e rattlers_small_mu rattlers_large_mu n_m_small_mu \
         marginal_line z_p_exponent phi_pR_p_exponent phi_mR_p_exponent; do verdict pass "$t" PASS; done
has pass "^z00 +3\.975 ± 0\.020 +paper +3\.975 ± 0\.008 +0\.00 +PASS "
has pass "^rattlers_large_mu .*\[mu = 1000, p = 5e-06\]"
if [ "$(grep -vc '^#' "$tmp/verify.tsv")" -eq $((nall + 1)) ] &&
   grep -q "^z00	3.975	0.020	paper	3.975	0.008	0	PASS	" "$tmp/verify.tsv"
then ok "verify.tsv: header and $n rows"; else bad "verify.tsv"; cat "$tmp/verify.tsv"; fi
# one fact, one target: the text's z(mu<<1), z(mu>>1) are z00, zinf
for t in z_small_mu z_large_mu marginal_p0; do
    if grep -q "^$t	" "$T"; then bad "targets.tsv still has $t"; else ok "no $t"; fi
done

# 2. the rule on one target (z00 3.975 +- 0.020): pass, fail with a small
#    error, fail with a large error, unresolved, no error bar
printf '%s\n' "name	value	tol	tol_by	table	column	error	status	select	where	hint" \
    "z00	3.975	0.020	paper	muscale	z00	z00_se	-	row	test	look at z00" > "$tmp/one.tsv"
case_z00() {   # NAME X E WANT_RC VERDICT
    printf 'z00\tz00_se\n%s\t%s\n' "$2" "$3" > "$tmp/m_$1.tsv"
    run "$1" "$4" --targets "$tmp/one.tsv" --muscale "$tmp/m_$1.tsv"
    verdict "$1" z00 "$5"
}
case_z00 edge_in   4.0160 0.010 0 PASS         # 2 sigma = 0.04472
case_z00 edge_out  4.0200 0.010 1 FAIL
case_z00 small_e   3.900  0.005 1 FAIL
case_z00 big_miss  4.50   0.021 1 FAIL         # hidden as NOT CHECKED before
has big_miss '^z00 .*FAIL .*hint: look at z00$'
case_z00 unres     3.99   0.030 0 UNRESOLVED   # consistent, e > t
has unres 'but e = 0\.03 > t = 0\.02'
case_z00 e_eq_t    3.975  0.020 0 PASS         # e = t is sharp enough
case_z00 no_err    3.975  nan   0 UNRESOLVED
has no_err 'no error bar'
case_z00 no_value  nan    0.01  0 UNRESOLVED   # data, no number: not "no data"
has no_value '^z00 .*UNRESOLVED +no value: no reason recorded$'
run unres_strict 1 --strict --targets "$tmp/one.tsv" --muscale "$tmp/m_unres.tsv"

# 3. outcomes of the fits: refused by the law is a FAIL with its reason,
#    undetermined is UNRESOLVED, no data is NOT CHECKED
printf '%s\n' "name	value	tol	tol_by	table	column	error	status	select	where	hint" \
    "b	0.77	0.10	paper	muscale	b	b_se	b_fit	row	test	b hint" > "$tmp/b.tsv"
case_b() {     # NAME OUTCOME WANT_RC VERDICT
    { echo "# b_fit: phi_pR0 vs mu: series is not monotonic at mu = 0.00316"
      printf 'b\tb_se\tb_fit\nnan\tnan\t%s\n' "$2"; } > "$tmp/mb_$1.tsv"
    run "$1" "$3" --targets "$tmp/b.tsv" --muscale "$tmp/mb_$1.tsv"
    verdict "$1" b "$4"
}
case_b refused -1 1 FAIL
has refused '^b .*FAIL +fit refused, the data contradict its law: phi_pR0 vs mu: series is not monotonic at mu = 0\.00316'
case_b undetermined -2 0 UNRESOLVED
case_b nodata 0 0 "NOT CHECKED"
case_b untested 3 0 "NOT CHECKED"
case_b ok_no_value 1 0 UNRESOLVED            # an ok fit that left no number
has ok_no_value '^b .*UNRESOLVED +no value: phi_pR0 vs mu: series is not monotonic'
run ok_no_value_strict 1 --strict --targets "$tmp/b.tsv" --muscale "$tmp/mb_ok_no_value.tsv"
{ printf 'b\tb_se\tb_fit\n0.7\t0.05\t7\n'; } > "$tmp/mb_bad.tsv"
run bad_outcome 3 --targets "$tmp/b.tsv" --muscale "$tmp/mb_bad.tsv"
#    a p -> 0 law rejected on every range: judged, and said
setcol "$d/zero.tsv" "$tmp/z_rej1.tsv" dml_fit 2 '$1 == 0.001'
{ echo "# dml_fit mu=0.001: the p^0.3333 law is rejected on every run"; cat "$tmp/z_rej1.tsv"; } > "$tmp/z_rej.tsv"
run lawrej 0 --targets "$T" --points "$d/points.tsv" --zero "$tmp/z_rej.tsv" --muscale "$d/muscale.tsv"
has lawrej '^marginal_line .*PASS .*note: the p\^0\.3333 law is rejected on every run'

# 4. the marginal line at every mu <= 0.1: one row off fails it, rows above
#    0.1 (n_m -> 0: trivially z ~ 3) and mu = 0 do not count
f=$tmp/fail; mkdir -p "$f"
setcol "$d/zero.tsv" "$f/z1.tsv" dml0 0.5 '$1 == 0.01'
run ml_fail 1 --targets "$T" --points "$d/points.tsv" --zero "$f/z1.tsv" --muscale "$d/muscale.tsv"
has ml_fail '^marginal_line .*FAIL .*worst of 5 rows at mu = 0\.01; 4 pass, 1 fail, 0 unresolved'
setcol "$d/zero.tsv" "$f/z2.tsv" dml0 0.5 '$1 > 0.11'
run ml_large 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z2.tsv" --muscale "$d/muscale.tsv"
has ml_large '^marginal_line .*PASS .*worst of 5 rows'
setcol "$d/zero.tsv" "$f/z3.tsv" dml0_se 0.2 '$1 == 0.01'
run ml_unres 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z3.tsv" --muscale "$d/muscale.tsv"
has ml_unres '^marginal_line .*UNRESOLVED .*worst of 5 rows at mu = 0\.01; 4 pass, 0 fail, 1 unresolved'

#    a value missing where the fits had data: every row judged, the count
#    said (4 of 5 without a value and the fifth passing once gave PASS)
small='$1 > 0 && $1 < 0.05'
setcol "$d/zero.tsv" "$f/z4.tsv" dml0 nan "$small"
run ml_nan 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z4.tsv" --muscale "$d/muscale.tsv"
has ml_nan '^marginal_line .*UNRESOLVED +4 of 5 rows without a value \(mu = 0\.001, 0\.00316228, 0\.01, 0\.0316228\); the first: no value: no reason recorded \[worst of 5 rows at mu = 0\.1; 1 pass, 0 fail, 4 unresolved, 0 not checked; 4 without a value\]'
has ml_nan "^verify: $((n - 1)) passed, 0 failed, 1 unresolved, 0 not checked$"
setcol "$f/z4.tsv" "$f/z5.tsv" dml_fit 0 "$small"          # the fits say no data there
run ml_nodata 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z5.tsv" --muscale "$d/muscale.tsv"
has ml_nodata '^marginal_line .*UNRESOLVED +4 of 5 rows .*1 pass, 0 fail, 0 unresolved, 4 not checked; 4 without a value\]'
setcol "$f/z5.tsv" "$f/z6.tsv" dml0 0.5 '$1 == 0.1'         # the fifth fails: FAIL
run ml_nan_fail 1 --targets "$T" --points "$d/points.tsv" --zero "$f/z6.tsv" --muscale "$d/muscale.tsv"
has ml_nan_fail '^marginal_line .*FAIL .*worst of 5 rows at mu = 0\.1; 0 pass, 1 fail'
setcol "$d/zero.tsv" "$f/z7a.tsv" dml0 nan '$1 > 0 && $1 <= 0.1'
setcol "$f/z7a.tsv" "$f/z7.tsv" dml_fit 0 '$1 > 0 && $1 <= 0.1'   # no row has data
run ml_none 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z7.tsv" --muscale "$d/muscale.tsv"
has ml_none '^marginal_line .*NOT CHECKED .*0 pass, 0 fail, 0 unresolved, 5 not checked; 5 without'

#    the weighted mean over mu: rows left out are named; below half the rows
#    with data it is UNRESOLVED (10 of 11 refused once judged the one left);
#    a free exponent at the edge of its range says so in zero.tsv
edge="lowest 6 pressures: free-exponent fit: chi2 keeps falling towards the edge beta = 0.02 of [0.02, 5]: the data do not select an exponent"
wm() {   # NAME AWK-CONDITION: phi_mR_beta_free NaN, with the reason, where it holds
    setcol "$d/zero.tsv" "$f/w1.tsv" phi_mR_beta_free nan "$2"
    { awk -F'\t' -v why="$edge" '/^#/ || !h { if (!/^#/) h = 1; next }
          { if ('"$2"') print "# phi_mR_beta_free mu=" $1 ": " why }' "$d/zero.tsv"
      cat "$f/w1.tsv"; } > "$f/w_$1.tsv"
    run "$1" 0 --targets "$T" --points "$d/points.tsv" --zero "$f/w_$1.tsv" --muscale "$d/muscale.tsv"
}
wm wm_one '$1 != 1'                                   # 1 of 13 rows with a value
has wm_one '^phi_mR_p_exponent .*UNRESOLVED +only 1 of 13 rows with data have a value \(fewer than half\), the first left out: mu = 0\.001: no value: lowest 6 pressures: free-exponent fit: chi2 keeps falling towards the edge'
has wm_one '^phi_mR_p_exponent .*\[weighted mean of 1 of 13 rows, chi2/dof nan; left out mu = 0\.001, '
wm wm_below '$1 < 1.5'                                # 7 of 13 left out: 6 used
has wm_below '^phi_mR_p_exponent .*UNRESOLVED +only 6 of 13 rows'
wm wm_half '$1 < 0.2'                                 # 5 of 13 left out: 8 used, judged
has wm_half '^phi_mR_p_exponent .*PASS .*e <= t; 5 of 13 rows left out, the first: mu = 0\.001: no value: lowest 6 pressures'
has wm_half '^phi_mR_p_exponent .*\[weighted mean of 8 of 13 rows, .*; left out mu = 0\.001, 0\.00316228, 0\.01, 0\.0316228, 0\.1\]'
setcol "$f/w_wm_one.tsv" "$f/w_nd.tsv" phi_mR_fit 0 '$1 != 1'   # no data there: not counted
run wm_nodata 0 --targets "$T" --points "$d/points.tsv" --zero "$f/w_nd.tsv" --muscale "$d/muscale.tsv"
has wm_nodata '^phi_mR_p_exponent .*PASS .*\[weighted mean of 1 of 1 rows'

# 4b. the marginal line under every other counting rule: shown, not counted; a
#     shown row that fails changes neither the summary nor the exit status
for r in e1e-8 e1e-4 e1e-2 e3e-2 jump; do
    has pass "^marginal_line_$r +0 ± 0\.05 +ours .*PASS .*\(shown, not counted\)$"
done
setcol "$d/zero.tsv" "$f/z4r.tsv" dml_jump0 0.5 '$1 == 0.01'
run rule_fail 0 --targets "$T" --points "$d/points.tsv" --zero "$f/z4r.tsv" --muscale "$d/muscale.tsv" \
    --tsv "$tmp/rule.tsv"
has rule_fail '^marginal_line_jump .*FAIL .*worst of 5 rows at mu = 0\.01.*\(shown, not counted\)$'
has rule_fail '^marginal_line +0 ± 0\.05 +ours .*PASS '
has rule_fail "^verify: $n passed, 0 failed, 0 unresolved, 0 not checked$"
if awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        $c["name"] == "marginal_line_jump" { j = $c["verdict"] "/" $c["counted"] }
        $c["name"] == "marginal_line" { m = $c["verdict"] "/" $c["counted"] }
        END { exit !(j == "FAIL/no" && m == "PASS/yes") }' "$tmp/rule.tsv"
then ok "verify.tsv: counted yes/no per target"; else bad "verify.tsv counted column"; cat "$tmp/rule.tsv"; fi
printf '%s\n' "name	value	tol	tol_by	table	column	error	status	select	where	hint	counted" \
    "z00	3.975	0.020	paper	muscale	z00	z00_se	-	row	test	-	maybe" > "$tmp/t_cnt.tsv"
run bad_counted 3 --targets "$tmp/t_cnt.tsv"
has bad_counted "counted 'maybe' is neither 'yes' nor 'no'"

# 5. no data: no small mu, no low p, no table; and several failures counted
u=$tmp/nc; mkdir -p "$u"
awk -F'\t' '/^#/ || !h { if (!/^#/) h = 1; print; next } $1 >= 0.1 && $2 >= 1e-4' "$d/points.tsv" > "$u/points.tsv"
awk -F'\t' '/^#/ || !h { if (!/^#/) h = 1; print; next } $1 >= 0.2' "$d/zero.tsv" > "$u/zero.tsv"
run nc 0 --targets "$T" --points "$u/points.tsv" --zero "$u/zero.tsv" --muscale "$d/muscale.tsv"
has nc '^n_m_small_mu .*NOT CHECKED +the scene has no mu <= 0\.01 \(smallest mu = 0\.1\)'
has nc '^rattlers_large_mu .*NOT CHECKED +the scene has no p <= 5e-05 at mu = 1000 \(smallest p = 0\.0002\)'
has nc "^marginal_line .*NOT CHECKED +no row with mu in the range 'all,mu>0,mu<=0\.1'"
has nc "^verify: $((n - 4)) passed, 0 failed, 0 unresolved, 4 not checked$"
run nc_strict 1 --strict --targets "$T" --points "$u/points.tsv" --zero "$u/zero.tsv" --muscale "$d/muscale.tsv"
run notables 0 --targets "$T" --zero "$d/zero.tsv"
has notables '^z00 .*NOT CHECKED +no muscale table given \(--muscale\)'
has notables "^verify: 4 passed, 0 failed, 0 unresolved, $((n - 4)) not checked$"
setcol "$d/muscale.tsv" "$f/m1.tsv" a 1.05
setcol "$d/points.tsv" "$f/points.tsv" rattler_fraction 0.3
run fails 1 --targets "$T" --points "$f/points.tsv" --zero "$d/zero.tsv" --muscale "$f/m1.tsv"
has fails '^a +0\.70 ± 0\.10 +paper +1\.05 ± 0\.04 .*FAIL .* hint: exponent of the small-mu law'
has fails "^verify: $((n - 3)) passed, 3 failed, 0 unresolved, 0 not checked$"

# 6. Student-t for means of few realizations: n_m_se 0.006 with n_real 2 is
#    0.006 t(1) / 1.96 = 0.0389; with 30 it is 0.006 x 1.0434
printf '%s\n' "name	value	tol	tol_by	table	column	error	status	select	where	hint" \
    "nm	1.0	0.15	ours	points	n_m	n_m_se*t:n_real	-	min_mu<=0.01,min_p<=5e-5	test	-" > "$tmp/t.tsv"
setcol "$d/points.tsv" "$tmp/p2.tsv" n_real 2
run t2 0 --targets "$tmp/t.tsv" --points "$tmp/p2.tsv"
has t2 '^nm +1\.0 ± 0\.15 +ours +0\.92177 ± 0\.0389 '
run t30 0 --targets "$tmp/t.tsv" --points "$d/points.tsv"
has t30 '^nm +1\.0 ± 0\.15 +ours +0\.92177 ± 0\.00626 '

# 7. weighted mean: error 1/sqrt(sum w), scaled by sqrt(chi2/dof) > 1
printf '%s\n' "name	value	tol	tol_by	table	column	error	status	select	where	hint" \
    "diff	1.5	0.1	ours	zero	A-B	sa|sb,sc	-	wmean	test	-" > "$tmp/expr.tsv"
printf 'mu\tA\tB\tsa\tsb\tsc\n0.1\t4.0\t2.4\t0.03\t0.04\t0.03\n1\t3.0\t1.5\t0.03\t0.01\t0.04\n' > "$tmp/z_expr.tsv"
#    rows: x = 1.6 +- 0.05 and 1.5 +- 0.05: mean 1.55 +- 0.0354, chi2/dof 2 -> 0.05
run expr 0 --targets "$tmp/expr.tsv" --zero "$tmp/z_expr.tsv"
has expr '^diff +1\.5 ± 0\.1 +ours +1\.55 ± 0\.05 .*PASS .*weighted mean of 2 of 2 rows, chi2/dof 2 \(error scaled by its root\)'
printf 'mu\tA\tB\tsa\tsb\tsc\n0.1\t4.0\t2.4\t0.03\t0.04\t0.03\n1\t3.0\t1.43\t0.03\t0.01\t0.04\n' > "$tmp/z_expr2.tsv"
run expr2 0 --targets "$tmp/expr.tsv" --zero "$tmp/z_expr2.tsv"
has expr2 '^diff .* 1\.585 ± 0\.0354 .*chi2/dof 0\.18\)?'

# 8. other fit ranges are shown next to the rule, not counted
setcol "$d/muscale.tsv" "$tmp/m_alt.tsv" a 1.05
run alt 0 --targets "$T" "${ALL[@]}" --alt all="$d/zero.tsv,$tmp/m_alt.tsv"
has alt '^ +range all: 1\.05 ± 0\.04 FAIL +\(shown, not counted\)'
has alt "^verify: $n passed, 0 failed, 0 unresolved, 0 not checked$"
run alt_bad 2 --targets "$T" "${ALL[@]}" --alt nolabel

# 9. errors: usage 2, bad input 3, unreadable file 4, no verdict lines
run usage 2 --points "$d/points.tsv"
run usage_extra 2 --targets "$T" extra
run missing_file 4 --targets "$T" --zero "$tmp/nope.tsv"
has missing_file 'nope\.tsv: cannot open'
run missing_targets 4 --targets "$tmp/none.tsv"
printf 'name\tvalue\ttol\n' > "$tmp/t_hdr.tsv"
run bad_header 3 --targets "$tmp/t_hdr.tsv"
has bad_header "header row lacks column 'tol_by'"
sed 's/^a\t0\.70\t0\.10\t/a\t0.70\tzero\t/' "$T" > "$tmp/t_tol.tsv"
run bad_tol 3 --targets "$tmp/t_tol.tsv"
has bad_tol "t_tol\.tsv:[0-9]+: tol 'zero' is not a number > 0"
sed 's/\trow\t/\tsmallest_mu\t/' "$T" > "$tmp/t_sel.tsv"
run bad_select 3 --targets "$tmp/t_sel.tsv"
awk -F'\t' 'BEGIN { OFS = "\t" } { if ($1 == "a") NF = 5; print }' "$T" > "$tmp/t_nf.tsv"
run bad_fields 3 --targets "$tmp/t_nf.tsv"
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ { print; next } !h { for (i = 1; i <= NF; i++) if ($i == "a_se") $i = "a_err"; h = 1 } { print }' \
    "$d/muscale.tsv" > "$tmp/m_col.tsv"
run missing_column 3 --targets "$T" --muscale "$tmp/m_col.tsv"
has missing_column "has no column 'a_se'"
if grep -q '^verify:' "$tmp/missing_column.out"; then bad "missing_column printed a summary"; else ok "missing_column: no summary"; fi
setcol "$d/zero.tsv" "$tmp/z_garbled.tsv" z0 abc '$1 == 1'
run garbled_table 3 --targets "$T" --zero "$tmp/z_garbled.tsv"

finish verify.sh
