#!/usr/bin/env bash
# figures.sh — every figures/*.gp script on small synthetic tables in the
# layouts of docs/FORMATS.md (tests/e2e/lib/synth.sh): each must write a
# non-empty PDF and PNG.  Also: a scene with other pressures and few mu (the
# loops over distinct values), NaN error bars, missing arguments.  Fig. 1's
# inset: no data point (error bar included) and no stretch of the marginal
# line inside its box, on these tables and on the published ones of
# results/paper_first3 (fig1.gp writes the box in data coordinates).
# Needs gnuplot (5.4, cairo terminals).  Set KEEP=DIR to keep the outputs.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/lib/synth.sh"
BUILD=${BUILD:-build}
. "$here/lib/check.sh"
workdir figures
out=${KEEP:-$tmp/out}
mkdir -p "$out"

command -v gnuplot >/dev/null || { echo "FAIL gnuplot not installed"; exit 1; }

# is_fig BASE: BASE.pdf is a PDF and BASE.png a PNG, both non-empty
is_fig() {
    [ -s "$1.pdf" ] && [ "$(head -c 4 "$1.pdf")" = "%PDF" ] &&
    [ -s "$1.png" ] && [ "$(head -c 4 "$1.png" | tail -c 3)" = "PNG" ]
}
# fig NAME OUTBASE ARGS...: run one script, expect success and both files
fig() {
    local name=$1 base=$2 err=$tmp/$(basename "$2").err; shift 2
    rm -f "$base.pdf" "$base.png"
    if gnuplot -c "$root/figures/$name.gp" "$base" "$@" 2>"$err" && is_fig "$base"; then
        if [ -s "$err" ]; then bad "$name -> $(basename "$base"): messages on stderr:"; cat "$err"
        else ok "$name -> $(basename "$base").pdf/.png"; fi
    else
        bad "$name -> $(basename "$base"): no figure (stderr below)"; cat "$err"
    fi
}

# inset_clear POINTS ZERO PMAX BOX: every point of the main panel of Fig. 1
# (p_target <= PMAX, and every p -> 0 estimate), its error bars included,
# and the line n_m = z - 3 lie outside BOX (columns z_lo z_hi n_m_lo
# n_m_hi); prints each intruder, fails if there is one
inset_clear() {
    awk -F'\t' -v pmax="$3" '
    function num(x) { return (x == "nan" || x == "") ? 0 : x + 0 }
    FNR == 1 { h = 0 }
    /^#/ { next }
    !h { delete c; for (i = 1; i <= NF; i++) c[$i] = i; h = 1; f++; next }
    f == 1 { zl = $c["z_lo"]; zh = $c["z_hi"]; nl = $c["n_m_lo"]; nh = $c["n_m_hi"]; next }
    function hit(what, z, ez, n, en) {
        if (z == "nan" || n == "nan") return
        z += 0; n += 0; ez = num(ez); en = num(en)
        if (z + ez >= zl && z - ez <= zh && n + en >= nl && n - en <= nh) {
            printf "  %s (z %g ± %g, n_m %g ± %g) inside the inset box [%g, %g] x [%g, %g]\n", what, z, ez, n, en, zl, zh, nl, nh
            bad++
        }
    }
    f == 2 && $c["p_target"] <= pmax * (1 + 1e-9) {
        hit("mu " $c["mu"] " p " $c["p_target"], $c["z"], $c["z_se"], $c["n_m"], $c["n_m_se"]) }
    f == 3 { hit("mu " $c["mu"] " p -> 0", $c["z0"], $c["z0_se"], $c["n_m0"], $c["n_m0_se"]) }
    END {
        if (f < 3) { print "  missing input"; exit 1 }
        if (zh - 3 >= nl && zl - 3 <= nh) {
            printf "  the marginal line crosses the inset box (n_m from %g to %g over its z range)\n", zl - 3, zh - 3; bad++ }
        exit bad > 0 }' "$4" "$1" "$2"
}
# inset FIG BASE POINTS ZERO [PMAX]: draw Fig. 1 with its box, then check it
inset() {
    local base=$1 pts=$2 zero=$3 pmax=${4:-1e300}
    if ! gnuplot -c "$root/figures/fig1.gp" "$base" "$pts" "$zero" "$pmax" "$base.box.tsv" 2>"$base.err" ||
       [ -s "$base.err" ] || [ ! -s "$base.box.tsv" ]; then
        bad "fig1 $(basename "$base"): no inset box written"; cat "$base.err"
    elif inset_clear "$pts" "$zero" "$pmax" "$base.box.tsv" > "$base.why"; then
        ok "fig1 $(basename "$base"): no data point and no marginal line inside the inset"
    else bad "fig1 $(basename "$base"): inset over the data:"; cat "$base.why"; fi
}

d=$tmp/paper; synth "$d"
fig fig1 "$out/fig1" "$d/points.tsv" "$d/zero.tsv"
fig fig1 "$out/fig1_pmax" "$d/points.tsv" "$d/zero.tsv" 3e-4
sc="0.001:$d/sc_6.tsv 0.32:$d/sc_1.tsv 1:$d/sc_0.tsv"
cm=""; for j in 0 1 2 3 4 5 6; do cm="$cm $(awk -v j=$j 'BEGIN { printf "%.6g", 10 ^ (-0.5 * j) }'):$d/cm_$j.tsv"; done
fig fig2 "$out/fig2" "$sc" "$cm" 2e-5
fig fig3 "$out/fig3" "$d/points.tsv" "$d/zero.tsv"
fig fig4 "$out/fig4" "$d/zero.tsv" "$d/muscale.tsv"

# a tiny-scene-like layout: two pressures the paper does not use, three mu
d2=$tmp/tiny; synth "$d2" "1e-3 1e-4" 3
fig fig1 "$out/fig1_tiny" "$d2/points.tsv" "$d2/zero.tsv"
fig fig3 "$out/fig3_tiny" "$d2/points.tsv" "$d2/zero.tsv"
fig fig4 "$out/fig4_tiny" "$d2/zero.tsv" "$d2/muscale.tsv"
fig fig2 "$out/fig2_one" "0.01:$d/sc_4.tsv" "0.01:$d/cm_4.tsv"

# NaN error bars (and a NaN value) must not break a figure
d3=$tmp/nan; synth "$d3"
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ { print; next }
    !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; print; next }
    { n++; $c["z0_se"] = "nan"; if (n == 2) $c["n_m0"] = "nan"
      if (n == 3) { $c["z_amp"] = "nan"; $c["phi_pR_beta"] = "nan" }; print }' "$d/zero.tsv" > "$d3/zero.tsv"
# a scene whose laws could not be fitted (every *_fit not ok): all NaN
awk -F'\t' 'BEGIN { OFS = "\t" } /^#/ { print; next } !h { h = 1; print; next }
    { for (i = 1; i <= NF; i++) $i = "nan"; print }' "$d/muscale.tsv" > "$d3/muscale_nan.tsv"
fig fig1 "$out/fig1_nan" "$d3/points.tsv" "$d3/zero.tsv"
fig fig3 "$out/fig3_nan" "$d3/points.tsv" "$d3/zero.tsv"
fig fig4 "$out/fig4_nan" "$d3/zero.tsv" "$d3/muscale.tsv"
fig fig4 "$out/fig4_unfitted" "$d3/zero.tsv" "$d3/muscale_nan.tsv"
# the inset: clear of the data on every table above and on the published
# paper_first3 tables (with the main panel's p <= 3e-4 of pipeline/scene.mk)
inset "$out/inset_paper" "$d/points.tsv" "$d/zero.tsv"
inset "$out/inset_pmax" "$d/points.tsv" "$d/zero.tsv" 3e-4
inset "$out/inset_tiny" "$d2/points.tsv" "$d2/zero.tsv"
inset "$out/inset_nan" "$d3/points.tsv" "$d3/zero.tsv"
inset "$out/inset_first3" "$root/results/paper_first3/points.tsv" "$root/results/paper_first3/zero.tsv" 3e-4
# ... and the check can fail: a box over a point and one the line crosses
printf '# tool: test\nz_lo\tz_hi\tn_m_lo\tn_m_hi\n3.5\t3.6\t0.5\t0.7\n' > "$tmp/box_line.tsv"
awk -F'\t' '!/^#/ && ++n == 2 { printf "# tool: test\nz_lo\tz_hi\tn_m_lo\tn_m_hi\n%.10g\t%.10g\t%.10g\t%.10g\n", \
    $5 - 0.01, $5 + 0.01, $9 - 0.01, $9 + 0.01 }' "$d/points.tsv" > "$tmp/box_point.tsv"
if inset_clear "$d/points.tsv" "$d/zero.tsv" 1e300 "$tmp/box_point.tsv" > "$tmp/why_point"; then
    bad "inset check: a box over a data point passed"
elif grep -q "inside the inset box" "$tmp/why_point"; then ok "inset check: a box over a data point is refused"
else bad "inset check: no reason given"; cat "$tmp/why_point"; fi
if inset_clear "$d/points.tsv" "$d/zero.tsv" 1e300 "$tmp/box_line.tsv" > "$tmp/why_line"; then
    bad "inset check: a box the marginal line crosses passed"
elif grep -q "marginal line crosses" "$tmp/why_line"; then ok "inset check: a box the marginal line crosses is refused"
else bad "inset check: no reason given for the line"; cat "$tmp/why_line"; fi

# a required column missing: a message naming it, exit status 3
sed 's/\tz_amp\t/\tz_ampl\t/' "$d/zero.tsv" > "$d3/zero_col.tsv"
gnuplot -c "$root/figures/fig1.gp" "$tmp/col" "$d/points.tsv" "$d3/zero_col.tsv" >"$tmp/col.out" 2>&1
rc=$?
if [ "$rc" -eq 3 ] && grep -q "required column 'z_amp' is missing" "$tmp/col.out"; then ok "fig1 names a missing column (exit 3)"
else bad "fig1 with a missing column: exit $rc"; cat "$tmp/col.out"; fi

# packing picture from tables in the jam_packing_tsv layout
pk=$tmp/pk; mkdir -p "$pk"
awk 'BEGIN { OFS = "\t"; L = 6.3; print "# tool: synthetic"; print "x", "y", "r", "rattler", "box"
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) {
        x = (i + 0.5 + 0.5 * (j % 2)) * 1.05; if (x >= L) x -= L
        print x, (j + 0.5) * 1.05, 0.5 + 0.03 * sin(7 * i + j), (i == 2 && j == 3) ? 1 : 0, L } }' > "$pk/disks.tsv"
awk 'BEGIN { OFS = "\t"; print "# tool: synthetic"; print "x1", "y1", "x2", "y2", "fn", "fn_norm", "m", "mobilised", "network"
    for (k = 0; k < 40; k++) { x = (k % 6) * 1.05 + 0.5; y = int(k / 6) * 1.05 + 0.5; f = 0.2 + (k % 7) * 0.4
        print x, y, x + 1.05, y + (k % 2) * 0.3, f * 1e-4, f, (k % 3 == 0) ? 1 : 0.4, (k % 3 == 0), (k % 11 != 0) } }' > "$pk/contacts.tsv"
fig packing "$out/packing" "$pk/disks.tsv" "$pk/contacts.tsv" "μ = 0.01, p = 2×10^{-5}"

# missing arguments: a usage message and a non-zero exit, no figure
for s in fig1 fig2 fig3 fig4 packing; do
    rm -f "$tmp/none.pdf" "$tmp/none.png"
    if gnuplot -c "$root/figures/$s.gp" "$tmp/none" >/dev/null 2>&1; then bad "$s without inputs exited 0"
    elif [ -e "$tmp/none.pdf" ] || [ -e "$tmp/none.png" ]; then bad "$s without inputs wrote a figure"
    else ok "$s without inputs fails"; fi
done
# a missing input file fails (gnuplot exits non-zero)
if gnuplot -c "$root/figures/fig1.gp" "$tmp/miss" "$tmp/nope.tsv" "$d/zero.tsv" >/dev/null 2>&1; then
    bad "fig1 with a missing points table exited 0"
else ok "fig1 with a missing points table fails"; fi

finish figures.sh
