# fig1.gp — Fig. 1 of Shundyak, van Hecke & van Saarloos, PRE 75, 010301(R):
# fully mobilised contacts per particle n_m against contact number z, one
# symbol per pressure, the p -> 0 estimates (filled black squares), and the
# marginal (generalised isostatic) line n_m = z - 3 with the hyperstatic
# region below it.  Inset: z and n_m against p^{1/3} with the fitted lines
# X0 + amp p^beta of zero.tsv, for the friction coefficients that are whole
# decades (all of them if there are none).
#
# usage:  gnuplot -c figures/fig1.gp OUTBASE POINTS.tsv ZERO.tsv [PMAX]
#   OUTBASE     writes OUTBASE.pdf and OUTBASE.png
#   POINTS.tsv  scene table points.tsv (FORMATS.md §4): columns mu p_target
#               z z_se n_m n_m_se; every distinct p_target is one symbol
#   ZERO.tsv    zero-pressure table zero.tsv (FORMATS.md §5): columns mu z0
#               z0_se n_m0 n_m0_se z_amp z_beta n_m_amp n_m_beta
#   PMAX        optional: show only pressures p_target <= PMAX in the main
#               panel (the paper's Fig. 1 shows p <= 2e-4: pass 3e-4); the
#               inset and the p -> 0 points always use every pressure
# Error bars: points X_se, p -> 0 X0_se (95% half-width / 1.96, src/lib/p0fit.h); a
# NaN error drops only the bar, not the symbol.
# Needs figures/common.gp and figures/distinct.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c fig1.gp OUTBASE POINTS.tsv ZERO.tsv"; exit status 2 }
OUTBASE = ARG1; POINTS = ARG2; ZERO = ARG3
PMAX = 1e300
if (ARGC >= 4 && ARG4 ne "") { eval "PMAX = ".ARG4 }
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
XMAX = STATS_max * 1.08
stats POINTS using (column("p_target") <= PMAX * (1 + 1e-9) ? column("n_m") : NaN) nooutput
YMAX = (STATS_max > 0.5 ? STATS_max : 0.5) * 1.2

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(4.8, 3.6) : term_png(4.8, 3.6))
    set multiplot
    # main panel
    reset
    set origin 0, 0; set size 1, 1
    set lmargin at screen 0.15; set rmargin at screen 0.72
    set bmargin at screen 0.16; set tmargin at screen 0.96
    set xlabel "z" offset 0, 0.3; set ylabel "n_m" offset 1.2, 0
    set xrange [2.95:*]; set yrange [-0.03:YMAX]
    set key outside right top spacing 1.2 samplen 1 font ",8"
    set errorbars small
    set label 1 "marginal:\nn_m = z − 3" at first 3 + 0.72 * YMAX - 0.06, 0.78 * YMAX right font ",8" front
    set label 2 "hyperstatic" at screen 0.60, 0.225 center font ",9" textcolor rgb "#555555"
    set mxtics 5; set mytics 5
    plot x - 3 with lines lw 1.5 lc rgb "black" notitle, \
         for [k = 1:NP] POINTS using (selp(k) ? column("z") : NaN):(column("n_m")):(column("z_se")):(column("n_m_se")) \
             with xyerrorbars pt ppt(PU[k], k) ps 1.0 lc rgb pcol(PU[k], k) notitle, \
         for [k = 1:NP] POINTS using (selp(k) ? column("z") : NaN):(column("n_m")) \
             with points pt ppt(PU[k], k) ps 1.0 lc rgb pcol(PU[k], k) title "p = ".plab(PU[k]), \
         ZERO using (column("z0")):(column("n_m0")):(column("z0_se")):(column("n_m0_se")) \
             with xyerrorbars pt 5 ps 1.0 lc rgb "black" notitle, \
         ZERO using (column("z0")):(column("n_m0")) with points pt 5 ps 1.0 lc rgb "black" title "p → 0"
    # inset: z (upper) and n_m (lower) against p^{1/3}
    reset
    set origin 0, 0; set size 1, 1
    set lmargin at screen 0.49; set rmargin at screen 0.705
    set bmargin at screen 0.31; set tmargin at screen 0.56
    unset xlabel; set label 13 "x: p^{1/3}" at graph 0.05, 0.45 left font ",7" front
    unset ylabel
    set label 11 "z" at graph 0.80, 0.55 font ",8" front
    set label 12 "n_m" at graph 0.80, 0.30 font ",8" front
    set tics font ",7"; set xtics 0.1 offset 0, 0.4; set ytics 1 offset 0.5, 0
    set xrange [0:XMAX]; set yrange [-0.1:*]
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
