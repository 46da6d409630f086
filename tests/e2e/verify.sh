#!/usr/bin/env bash
# verify.sh — jam_verify on synthetic tables (tests/e2e/lib/synth.sh) made to
# pass, to fail and to be not checkable; the verdict lines, the summary line
# and the exit codes (paper_targets/README.md).
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/lib/synth.sh"
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
V=$BUILD/bin/jam_verify
T=$root/paper_targets/targets.tsv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fails=$((fails + 1)); }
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
verdict() { has "$1" "^$2 +expected .* $3 \("; }
# setcol IN OUT COL VALUE [AWK-CONDITION]: set a column (on matching rows)
setcol() {
    awk -F'\t' -v col="$3" -v val="$4" 'BEGIN { OFS = "\t" } /^#/ { print; next }
        !h { for (i = 1; i <= NF; i++) if ($i == col) c = i; h = 1; print; next }
        { if ('"${5:-1}"') $c = val; print }' "$1" > "$2"
}

d=$tmp/pass; synth "$d"
ALL=(--points "$d/points.tsv" --zero "$d/zero.tsv" --muscale "$d/muscale.tsv")

# 1. everything passes
run pass 0 --targets "$T" "${ALL[@]}"
n=$(grep -vc '^#' "$T"); n=$((n - 1))      # targets = rows minus the header
has pass "^verify: $n passed, 0 failed, 0 not checked$"
for t in z_small_mu z_large_mu z00 phi00 zinf phiinf a b c e rattlers_small_mu \
         rattlers_large_mu n_m_small_mu marginal_p0 z_p_exponent phi_pR_p_exponent \
         phi_mR_p_exponent; do verdict pass "$t" PASS; done
has pass "^z00 +expected 3\.975 ± 0\.020 \(paper\) +obtained 3\.975 ± 0\.008 "
has pass "^z_small_mu .*\[zero z0, mu = 0\.001;"
has pass "^rattlers_large_mu .*points rattler_fraction, mu = 1000, p = 5e-06;"

# a frictionless row (z = 4, n_m = 0: isostatic at mu = 0) is left out of
# the marginal-line check by its select 'all,mu>0'
z0row=$tmp/z0row.tsv
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ { print; next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; print; next }
    !done { keep = $0; $c["mu"] = 0; $c["z0"] = 4.0; $c["n_m0"] = 0; print; $0 = keep; done = 1 } { print }' \
    "$d/zero.tsv" > "$z0row"
run mu0 0 --targets "$T" --points "$d/points.tsv" --zero "$z0row" --muscale "$d/muscale.tsv"
has mu0 '^marginal_p0 .*PASS .*worst of 13 rows at mu = 0\.001; 13 pass, 0 fail'

# 2. failures: a wrong exponent, one mu off the marginal line, a rattler excess
f=$tmp/fail; mkdir -p "$f"
setcol "$d/muscale.tsv" "$f/muscale.tsv" a 1.05
setcol "$d/zero.tsv" "$f/zero.tsv" n_m0 0.5 '$1 == 0.01'
setcol "$d/points.tsv" "$f/points.tsv" rattler_fraction 0.3
run fail 1 --targets "$T" --points "$f/points.tsv" --zero "$f/zero.tsv" --muscale "$f/muscale.tsv"
verdict fail a FAIL
has fail '^a +expected 0\.70 ± 0\.10 \(paper\) +obtained 1\.05 ± 0\.04 +FAIL \(\|diff\| 0\.35 > 0\.128\).* hint: exponent of the small-mu law'
verdict fail marginal_p0 FAIL
has fail '^marginal_p0 .*worst of 13 rows at mu = 0\.01; 12 pass, 1 fail, 0 unresolved'
verdict fail rattlers_small_mu FAIL
verdict fail rattlers_large_mu FAIL
verdict fail z00 PASS
has fail "^verify: $((n - 4)) passed, 4 failed, 0 not checked$"

# 3. not checkable: no small mu, no low p, nan values, error bars too wide,
#    a table not given
u=$tmp/nc; mkdir -p "$u"
awk -F'\t' '/^#/ || !h { if (!/^#/) h = 1; print; next } $1 >= 0.1 && $2 >= 1e-4' "$d/points.tsv" > "$u/points.tsv"
awk -F'\t' '/^#/ || !h { if (!/^#/) h = 1; print; next } $1 >= 0.1' "$d/zero.tsv" > "$u/zero.tsv"
setcol "$d/muscale.tsv" "$u/m1.tsv" a_se 0.2        # error 0.2 > tol 0.10
setcol "$u/m1.tsv" "$u/muscale.tsv" b nan            # fit not possible
run nc 0 --targets "$T" --points "$u/points.tsv" --zero "$u/zero.tsv" --muscale "$u/muscale.tsv"
verdict nc z_small_mu "NOT CHECKED"
has nc '^z_small_mu .*NOT CHECKED \(the scene has no mu <= 0\.01 \(smallest mu = 0\.1\)\)'
has nc '^n_m_small_mu .*NOT CHECKED \(the scene has no mu <= 0\.01'
has nc '^rattlers_large_mu .*NOT CHECKED \(the scene has no p <= 5e-05 at mu = 1000 \(smallest p = 0\.0002\)\)'
has nc '^a +.*NOT CHECKED \(error bar 0\.2 > tolerance 0\.1: the scene cannot resolve it\)'
has nc '^b +.*obtained - +NOT CHECKED \(value is nan'
verdict nc z_large_mu PASS
has nc "^verify: $((n - 6)) passed, 0 failed, 6 not checked$"
run nc_strict 1 --strict --targets "$T" --points "$u/points.tsv" --zero "$u/zero.tsv" --muscale "$u/muscale.tsv"
run notables 0 --targets "$T" --zero "$d/zero.tsv"
has notables '^z00 .*NOT CHECKED \(no muscale table given \(--muscale\)\)'
has notables '^n_m_small_mu .*NOT CHECKED \(no points table given \(--points\)\)'
has notables "^verify: 6 passed, 0 failed, $((n - 6)) not checked$"

# 4. the pass rule at its edge: |x - v| <= sqrt(tol^2 + (2 err)^2)
#    v = 3.98, tol = 0.02, err = 0.006: bound 0.0233238...
printf '%s\n' "name	value	tol	tol_by	table	column	error	select	where	hint" \
    "edge	3.98	0.02	paper	muscale	z00	z00_se	row	test	edge hint" > "$tmp/edge.tsv"
printf 'z00\tz00_se\n4.0033\t0.006\n' > "$tmp/m_in.tsv"
printf 'z00\tz00_se\n4.0034\t0.006\n' > "$tmp/m_out.tsv"
printf 'z00\tz00_se\n3.98\t0.0201\n' > "$tmp/m_wide.tsv"
run edge_in 0 --targets "$tmp/edge.tsv" --muscale "$tmp/m_in.tsv"
verdict edge_in edge PASS
run edge_out 1 --targets "$tmp/edge.tsv" --muscale "$tmp/m_out.tsv"
has edge_out '^edge .*FAIL .* hint: edge hint$'
run edge_wide 0 --targets "$tmp/edge.tsv" --muscale "$tmp/m_wide.tsv"
verdict edge_wide edge "NOT CHECKED"
# difference columns, max-of-two and quadrature errors, weighted mean
printf '%s\n' "name	value	tol	tol_by	table	column	error	select	where	hint" \
    "diff	1.5	0.1	ours	zero	A-B	sa|sb,sc	wmean	test	-" > "$tmp/expr.tsv"
printf 'mu\tA\tB\tsa\tsb\tsc\n0.1\t4.0\t2.4\t0.03\t0.04\t0.03\n1\t3.0\t1.5\t0.03\t0.01\t0.04\n' > "$tmp/z_expr.tsv"
#    rows: x = 1.6, err 0.05 and x = 1.5, err 0.05 -> mean 1.55 +- 0.0353553
run expr 0 --targets "$tmp/expr.tsv" --zero "$tmp/z_expr.tsv"
has expr '^diff +expected 1\.5 ± 0\.1 \(ours\) +obtained 1\.55 ± 0\.035 +PASS .*weighted mean of 2 of 2 rows'

# 5. errors: usage 2, bad input 3, unreadable file 4, no verdict lines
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
sed 's/\tmin_mu<=0\.01\t/\tsmallest_mu\t/' "$T" > "$tmp/t_sel.tsv"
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

[ "$fails" -eq 0 ] && echo "verify.sh: all passed" || echo "verify.sh: $fails failed"
[ "$fails" -eq 0 ]
