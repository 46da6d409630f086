#!/usr/bin/env bash
# branch_summary.sh ROWS.tsv — the drag-off branches study's table
# (pipeline/branches.mk) from the per-packing rows of branch_rows.sh: per
# (mu, p_target), whether its packings' final radius scales rs_final fall
# into two branches, and each branch's z, φ₊R and rattler fraction.
# The rule, fixed before looking at any branch's statistics: sort the
# point's rs_final; the largest gap between neighbours splits them into a
# low and a high group; the point (of 3 packings or more) has two branches
# when the gap is more than GAP_RATIO (default 3) times the larger of the
# two groups' standard deviations (a group of one packing has none and
# counts 0; column gap_ratio: that ratio, so the verdict's sensitivity to
# the 3 is in the table).  Else one
# branch: the high group's columns are then nan and the low one's hold all.
# Mean ± standard error over the packings of a group.  dz_off: how far the
# contact number of all grains fell once the drag was off (z_all_drag_on −
# z_all_min_drag_off of branch_rows.sh), over the group's packings whose
# event log has both (n_traced of the point's).
# Exit: 0 ok, 2 usage, 3 a column missing (named).
set -euo pipefail
[ $# -eq 1 ] && [ -r "$1" ] || { echo "usage: branch_summary.sh ROWS.tsv" >&2; exit 2; }
rows=$1
ratio=${GAP_RATIO:-3}
{
grep '^# code_version: ' "$rows" | sort -u || true
echo "# tool: branch_summary.sh (pipeline/branches.mk) from $(basename "$rows")"
echo "# two branches: largest gap in sorted rs_final > $ratio x the larger group's s.d. (a lone packing's: 0), >= 3 packings"
{ grep -v -m 1 '^#' "$rows"; grep -v '^#' "$rows" | tail -n +2 | sort -t$'\t' -k1,1g -k2,2g -k8,8g; } |
awk -F'\t' -v ratio="$ratio" -v rows="$rows" '
function mean(a, lo, hi,    s, i) { s = 0; for (i = lo; i <= hi; i++) s += a[i]; return s / (hi - lo + 1) }
function sd(a, lo, hi,    m, s, i) { if (hi <= lo) return 0; m = mean(a, lo, hi); s = 0
    for (i = lo; i <= hi; i++) s += (a[i] - m) ^ 2; return sqrt(s / (hi - lo)) }
function mse(a, lo, hi) { if (hi < lo) return "nan\tnan"
    return sprintf("%.6g\t", mean(a, lo, hi)) (hi > lo ? sprintf("%.3g", sd(a, lo, hi) / sqrt(hi - lo + 1)) : "nan") }
function msesub(a, ok, lo, hi,    b, i, m) {   # mse over the entries ok[] marks
    m = 0; for (i = lo; i <= hi; i++) if (ok[i]) b[++m] = a[i]
    return mse(b, 1, m) }
function flush(    i, g, at, two, lo_sd, hi_sd, big, gr, hi_lo) {
    if (!n) return
    g = 0; at = 0
    for (i = 1; i < n; i++) if (rs[i + 1] - rs[i] > g) { g = rs[i + 1] - rs[i]; at = i }
    two = 0; gr = "nan"
    if (n >= 3) {   # a lone packing has no s.d.: the other group'"'"'s sets the scale
        lo_sd = sd(rs, 1, at); hi_sd = sd(rs, at + 1, n); big = lo_sd > hi_sd ? lo_sd : hi_sd
        gr = big > 0 ? sprintf("%.3g", g / big) : "inf"
        two = big == 0 || g > ratio * big }
    hi_lo = two ? at + 1 : n + 1
    printf "%s\t%s\t%d\t%.6g\t%.6g\t%.3g\t%s\t%s\t%d", cmu, cp, n, rs[1], rs[n], g, gr, two ? 2 : 1, n - hi_lo + 1
    printf "\t%s\t%s\t%s\t%s", mse(rs, 1, hi_lo - 1), mse(z, 1, hi_lo - 1), mse(phi, 1, hi_lo - 1), mse(rat, 1, hi_lo - 1)
    printf "\t%s\t%s\t%s\t%s", mse(rs, hi_lo, n), mse(z, hi_lo, n), mse(phi, hi_lo, n), mse(rat, hi_lo, n)
    nt = 0; for (i = 1; i <= n; i++) nt += traced[i]
    printf "\t%d\t%s\t%s\n", nt, msesub(dz, traced, 1, hi_lo - 1), msesub(dz, traced, hi_lo, n)
    n = 0 }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     split("mu p_target z phi_pR rattler_fraction rs_final z_all_drag_on z_all_min_drag_off", k, " ")
     for (i in k) if (!(k[i] in c)) { print "branch_summary.sh: " rows ": no column " k[i] > "/dev/stderr"; bad = 1; exit 3 }
     printf "mu\tp_target\tn\trs_min\trs_max\tgap\tgap_ratio\tbranches\tn_high"
     split("low high", b, " ")
     for (j = 1; j <= 2; j++) printf "\trs_%s\trs_%s_se\tz_%s\tz_%s_se\tphi_pR_%s\tphi_pR_%s_se\trattlers_%s\trattlers_%s_se",
         b[j], b[j], b[j], b[j], b[j], b[j], b[j], b[j]
     printf "\tn_traced\tdz_off_low\tdz_off_low_se\tdz_off_high\tdz_off_high_se\n"; next }
$c["mu"] != cmu || $c["p_target"] != cp { flush(); cmu = $c["mu"]; cp = $c["p_target"] }
{ n++; rs[n] = $c["rs_final"]; z[n] = $c["z"]; phi[n] = $c["phi_pR"]; rat[n] = $c["rattler_fraction"]
  traced[n] = $c["z_all_drag_on"] != "nan" && $c["z_all_min_drag_off"] != "nan"
  dz[n] = traced[n] ? $c["z_all_drag_on"] - $c["z_all_min_drag_off"] : 0 }
END { if (bad) exit 3; flush() }'
}
