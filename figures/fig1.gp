# fig1.gp — Fig. 1 of Shundyak, van Hecke & van Saarloos, PRE 75, 010301(R):
# fully mobilised contacts per particle n_m against contact number z, one
# symbol per pressure, the p -> 0 estimates (filled black squares), and the
# marginal (generalised isostatic) line n_m = z - 3 with the hyperstatic
# region below it.  Inset: z and n_m against p^{1/3} with the fitted lines
# X0 + amp p^beta of zero.tsv, for the friction coefficients that are whole
# decades (all of them if there are none).  p is in units of E<d>.
# The inset sits in the upper left, above the marginal line, where no data
# lie: its box (frame, tick labels and axis label) is placed above every
# point of the main panel, error bars included, and above the line over its
# z range; the n_m axis is lengthened when that leaves too little room.
#
# usage:  gnuplot -c figures/fig1.gp OUTBASE POINTS.tsv ZERO.tsv [PMAX [BOX.tsv]]
#   OUTBASE     writes OUTBASE.pdf and OUTBASE.png
#   POINTS.tsv  scene table points.tsv (FORMATS.md §4): columns mu p_target
#               z z_se n_m n_m_se; every distinct p_target is one symbol
#   ZERO.tsv    zero-pressure table zero.tsv (FORMATS.md §5): columns mu z0
#               z0_se n_m0 n_m0_se z_amp z_beta n_m_amp n_m_beta
#   PMAX        optional: show only pressures p_target <= PMAX in the main
#               panel (the paper's Fig. 1 shows p <= 2e-4: pass 3e-4); the
#               inset and the p -> 0 points always use every pressure
#   BOX.tsv     optional: writes the inset's box in data coordinates of the
#               main panel (columns z_lo z_hi n_m_lo n_m_hi), for
#               tests/e2e/figures.sh to check that no data point lies in it
# Error bars: points X_se, p -> 0 X0_se (95% half-width / 1.96, src/analysis/p0fit.h); a
# NaN error drops only the bar, not the symbol.
# Needs figures/common.gp and figures/distinct.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c fig1.gp OUTBASE POINTS.tsv ZERO.tsv [PMAX [BOX.tsv]]"; exit status 2 }
OUTBASE = ARG1; POINTS = ARG2; ZERO = ARG3
PMAX = 1e300
if (ARGC >= 4 && ARG4 ne "") { eval "PMAX = ".ARG4 }
BOXFILE = (ARGC >= 5) ? ARG5 : ""
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

call FIGDIR."distinct.gp" POINTS "p_target"
# pressures shown in the main panel, descending as in the caption
NP = 0; array PU[NDV > 0 ? NDV : 1]
do for [i = NDV:1:-1] { if (DV[i] <= PMAX * (1 + 1e-9)) { NP = NP + 1; PU[NP] = DV[i] } }
selp(k) = near(column("p_target"), PU[k])

# Zero-pressure fits, one row per mu, kept in arrays for the inset's lines
# (vcol: a NaN fit gives a NaN entry, not a shifted array).
call FIGDIR."header.gp" POINTS "mu p_target z z_se n_m n_m_se"
call FIGDIR."header.gp" ZERO "mu z0 z0_se n_m0 n_m0_se z_amp z_beta n_m_amp n_m_beta"
stats ZERO using (column("mu")) nooutput
NM = STATS_records
array MU[NM]; array Z0[NM]; array ZA[NM]; array ZB[NM]; array N0[NM]; array NA[NM]; array NB[NM]
_i = 0
stats ZERO using (_i = _i + 1, MU[_i] = column("mu"), Z0[_i] = vcol("z0"), \
    ZA[_i] = vcol("z_amp"), ZB[_i] = vcol("z_beta"), N0[_i] = vcol("n_m0"), \
    NA[_i] = vcol("n_m_amp"), NB[_i] = vcol("n_m_beta"), 0) nooutput
# Inset friction coefficients: whole decades, else every one.
isdecade(mu) = abs(log10(mu) - floor(log10(mu) + 0.5)) < 0.02
NDEC = 0
do for [i = 1:NM] { if (isdecade(MU[i])) { NDEC = NDEC + 1 } }
inset(i) = (NDEC == 0 || isdecade(MU[i]))
selmu(i) = near(column("mu"), MU[i])

stats POINTS using (column("p_target")**(1.0/3)) nooutput
XMAX = STATS_max * 1.06
# inset x axis: a little left of 0, so that the p -> 0 squares stand clear
# of the frame, and three or four ticks
XMIN = -0.08 * XMAX
XTIC = nicestep(XMAX / 3.5)
stats POINTS using (column("z")) nooutput
ZINMAX = STATS_max

# Main panel ranges: every point and error bar shown (p <= PMAX and the
# p -> 0 estimates), a margin of 4% on each side; a NaN error counts as 0.
se0(v) = (v == v ? v : 0)
inmain = 'column("p_target") <= PMAX * (1 + 1e-9)'
ZLO = 2.95; ZHI = 3.2; NLO = -0.03; NHI = 0.5
# (accumulated in the using expression: a stats over no valid point, e.g. a
# PMAX below every pressure, would stop the script)
lo(a, b) = (b == b && b < a) ? b : a
hi(a, b) = (b == b && b > a) ? b : a
stats POINTS using ((@inmain) ? (ZLO = lo(ZLO, column("z") - se0(vcol("z_se"))), \
    ZHI = hi(ZHI, column("z") + se0(vcol("z_se"))), NHI = hi(NHI, column("n_m") + se0(vcol("n_m_se")))) : 0, 0) nooutput
stats ZERO using (ZLO = lo(ZLO, vcol("z0") - se0(vcol("z0_se"))), ZHI = hi(ZHI, vcol("z0") + se0(vcol("z0_se"))), \
    NHI = hi(NHI, vcol("n_m0") + se0(vcol("n_m0_se"))), 0) nooutput
_w = ZHI - ZLO; ZLO = ZLO - 0.04 * _w; ZHI = ZHI + 0.04 * _w
NHI = NHI + 0.04 * (NHI - NLO)

# The inset's box in graph coordinates of the main panel: a fixed width at
# the left, a fixed height at the top.  Its lower edge must clear (by
# IPAD of the axis) the highest point or bar end, and the marginal line,
# over the box's z range; if it does not, the n_m axis is lengthened until
# it does.
IGX0 = 0.02; IGX1 = 0.52; IGH = 0.45; IGTOP = 0.98; IPAD = 0.025
IZLO = ZLO + IGX0 * (ZHI - ZLO); IZHI = ZLO + IGX1 * (ZHI - ZLO)
# the highest n_m of anything drawn under the box's z range
overlap(z, e) = z - e <= IZHI && z + e >= IZLO
IBOT = IZHI - 3
stats POINTS using ((@inmain) && overlap(column("z"), se0(vcol("z_se"))) ? \
    IBOT = hi(IBOT, column("n_m") + se0(vcol("n_m_se"))) : 0, 0) nooutput
stats ZERO using (overlap(vcol("z0"), se0(vcol("z0_se"))) ? IBOT = hi(IBOT, vcol("n_m0") + se0(vcol("n_m0_se"))) : 0, 0) nooutput
# (IBOT - NLO) / (NHI - NLO) + IPAD <= IGTOP - IGH
_need = NLO + (IBOT - NLO) / (IGTOP - IGH - IPAD)
NHI = (_need > NHI ? _need : NHI)
INLO = NLO + (IGTOP - IGH) * (NHI - NLO); INHI = NLO + IGTOP * (NHI - NLO)
if (BOXFILE ne "") {
    set print BOXFILE
    print "# tool: figures/fig1.gp (the inset's box in data coordinates of the main panel)"
    print "z_lo\tz_hi\tn_m_lo\tn_m_hi"
    print sprintf("%.10g\t%.10g\t%.10g\t%.10g", IZLO, IZHI, INLO, INHI)
    unset print
}

# main panel and inset in screen coordinates
PL = 0.15; PR = 0.72; PB = 0.16; PT = 0.96
sx(g) = PL + g * (PR - PL); sy(g) = PB + g * (PT - PB)

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(4.8, 3.6) : term_png(4.8, 3.6))
    set multiplot
    # main panel
    reset
    eval BARS
    set origin 0, 0; set size 1, 1
    set lmargin at screen PL; set rmargin at screen PR
    set bmargin at screen PB; set tmargin at screen PT
    set xlabel "z" offset 0, 0.3; set ylabel "n_m" offset 1.2, 0
    set xrange [ZLO:ZHI]; set yrange [NLO:NHI]
    set key outside right top spacing 1.2 samplen 1 font ",8" title PNAME
    set label 2 "hyperstatic" at graph 0.97, 0.07 right font ",9" textcolor rgb "#555555"
    set mxtics 5; set mytics 5
    plot for [k = 1:NP] POINTS using (selp(k) ? column("z") : NaN):(column("n_m")):(column("z_se")):(column("n_m_se")) \
             with xyerrorbars pt ppt(PU[k], k) ps 1.0 lc rgb pcol(PU[k], k) notitle, \
         for [k = 1:NP] POINTS using (selp(k) ? column("z") : NaN):(column("n_m")) \
             with points pt ppt(PU[k], k) ps 1.0 lc rgb pcol(PU[k], k) title plab(PU[k]), \
         ZERO using (column("z0")):(column("n_m0")):(column("z0_se")):(column("n_m0_se")) \
             with xyerrorbars pt 5 ps 1.0 lc rgb "black" notitle, \
         ZERO using (column("z0")):(column("n_m0")) with points pt 5 ps 1.0 lc rgb "black" title "→ 0 (fit)", \
         x - 3 with lines lw 1.5 lc rgb "black" title "n_m = z − 3\n(marginal)"
    # inset: z (upper) and n_m (lower) against p^{1/3}; its frame inside its
    # box, room left for the tick labels and below for the axis label
    reset
    eval BARS
    set origin 0, 0; set size 1, 1
    set lmargin at screen sx(IGX0) + 0.05; set rmargin at screen sx(IGX1) - 0.01
    set bmargin at screen sy(IGTOP - IGH) + 0.085; set tmargin at screen sy(IGTOP) - 0.01
    set xlabel proot("1/3") font ",7" offset 0, 1.1
    unset ylabel
    # the labels in the gap between the z curves (z >= 2.9) and the n_m
    # curves (n_m <= 1.2), at the right
    set label 11 "z" at first XMAX, 2.5 right offset -0.3, 0 font ",8" front
    set label 12 "n_m" at first XMAX, 1.8 right offset -0.3, 0 font ",8" front
    set tics font ",7"; set xtics XTIC offset 0, 0.4 format "%g"; set ytics 1 offset 0.5, 0
    set mxtics 2
    set xrange [XMIN:XMAX]; set yrange [-0.15:ZINMAX * 1.06]
    set key off
    set object 1 rect from graph 0, 0 to graph 1, 1 behind fc rgb "white" fs solid 1.0 noborder
    plot for [i = 1:NM] (inset(i) ? Z0[i] + ZA[i] * x**(3 * ZB[i]) : NaN) with lines lw 0.8 lc rgb mucol(MU[i]), \
         for [i = 1:NM] (inset(i) ? N0[i] + NA[i] * x**(3 * NB[i]) : NaN) with lines lw 0.8 dt 2 lc rgb mucol(MU[i]), \
         for [i = 1:NM] POINTS using (inset(i) && selmu(i) ? column("p_target")**(1.0/3) : NaN):(column("z")) \
             with points pt 6 ps 0.35 lc rgb mucol(MU[i]), \
         for [i = 1:NM] POINTS using (inset(i) && selmu(i) ? column("p_target")**(1.0/3) : NaN):(column("n_m")) \
             with points pt 7 ps 0.35 lc rgb mucol(MU[i]), \
         for [i = 1:NM] ZERO using (inset(i) && selmu(i) ? 0 : NaN):(column("z0")) with points pt 5 ps 0.4 lc rgb "black", \
         for [i = 1:NM] ZERO using (inset(i) && selmu(i) ? 0 : NaN):(column("n_m0")) with points pt 5 ps 0.4 lc rgb "black"
    unset multiplot
    set output
}
