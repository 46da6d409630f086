# fig3.gp — Fig. 3 of Shundyak, van Hecke & van Saarloos, PRE 75, 010301(R):
# contact number z and packing fractions phi_+R (rattlers included) and
# phi_-R (rattlers excluded) against friction and pressure.
#   (a-c) z, phi_+R, phi_-R against mu (log axis), one symbol per pressure
#         (symbols of the caption), plus the p = 0 estimates (filled squares);
#   (d-f) the same against p^beta, beta the exponent of the fixed-exponent
#         fit in zero.tsv (Hertz: 1/3 for z and phi_-R, 2/3 for phi_+R), with
#         the fitted lines X0 + amp p^beta, colour = mu (colour bar), symbol =
#         pressure, p = 0 estimates (black squares) at the left edge.
#
# usage:  gnuplot -c figures/fig3.gp OUTBASE POINTS.tsv ZERO.tsv
#   OUTBASE     writes OUTBASE.pdf and OUTBASE.png
#   POINTS.tsv  scene table points.tsv (FORMATS.md §4): columns mu p_target
#               X X_se for X in z phi_pR phi_mR; every distinct p_target is
#               one symbol, every distinct mu one colour
#   ZERO.tsv    zero.tsv (FORMATS.md §5): mu X0 X0_se X_amp X_beta
# Error bars: points X_se, p = 0 X0_se; a NaN error drops only the bar.
# Needs figures/common.gp and figures/distinct.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c fig3.gp OUTBASE POINTS.tsv ZERO.tsv"; exit status 2 }
OUTBASE = ARG1; POINTS = ARG2; ZERO = ARG3
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

call FIGDIR."distinct.gp" POINTS "p_target"
NP = NDV; array PU[NP > 0 ? NP : 1]
do for [i = 1:NP] { PU[i] = DV[NP + 1 - i] }          # descending, as in the caption
selp(k) = near(column("p_target"), PU[k])

QN = "z phi_pR phi_mR"
QLAB = "z φ_{+R} φ_{−R}"
call FIGDIR."header.gp" POINTS "mu p_target z z_se phi_pR phi_pR_se phi_mR phi_mR_se"
call FIGDIR."header.gp" ZERO "mu z0 z0_se z_amp z_beta phi_pR0 phi_pR0_se phi_pR_amp phi_pR_beta phi_mR0 phi_mR0_se phi_mR_amp phi_mR_beta"
stats ZERO using (column("mu")) nooutput
NM = STATS_records
array MU[NM]; array X0[3 * NM]; array XA[3 * NM]; array XB[3 * NM]
do for [q = 1:3] {
    _i = 0
    stats ZERO using (_i = _i + 1, MU[_i] = column("mu"), \
        X0[(q - 1) * NM + _i] = vcol(word(QN, q)."0"), \
        XA[(q - 1) * NM + _i] = vcol(word(QN, q)."_amp"), \
        XB[(q - 1) * NM + _i] = vcol(word(QN, q)."_beta"), 0) nooutput
}
MUCOL_LO = MU[1]; MUCOL_HI = MU[1]
do for [i = 1:NM] { MUCOL_LO = (MU[i] < MUCOL_LO ? MU[i] : MUCOL_LO); MUCOL_HI = (MU[i] > MUCOL_HI ? MU[i] : MUCOL_HI) }
if (MUCOL_HI <= MUCOL_LO) { MUCOL_HI = MUCOL_LO * 10 }
# x axis exponent of panels d-f: the fit exponent of the first row with one
# (the Hertz value if none)
betalab(b) = abs(b - 1.0/3) < 1e-6 ? "1/3" : abs(b - 2.0/3) < 1e-6 ? "2/3" : \
             abs(b - 0.5) < 1e-6 ? "1/2" : sprintf("%.3g", b)
array BX[3]
do for [q = 1:3] {
    BX[q] = NaN
    do for [i = NM:1:-1] { if (XB[(q - 1) * NM + i] == XB[(q - 1) * NM + i]) { BX[q] = XB[(q - 1) * NM + i] } }
    if (BX[q] != BX[q]) { BX[q] = (q == 2 ? 2.0 / 3 : 1.0 / 3) }
}
array XMX[3]; array XTS[3]
do for [q = 1:3] {
    stats POINTS using (column("p_target")**BX[q]) nooutput
    XMX[q] = STATS_max * 1.06
    XTS[q] = nicestep(XMX[q] / 4)
}
selmu(i) = near(column("mu"), MU[i])
cbval(mu) = log10(mu)

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(7.5, 4.8) : term_png(7.5, 4.8))
    set multiplot
    PW = 0.23; PX0 = 0.075; PG = 0.085
    do for [q = 1:3] {
        # (a-c) against mu
        reset
        set lmargin at screen PX0 + (q - 1) * (PW + PG); set rmargin at screen PX0 + (q - 1) * (PW + PG) + PW
        set bmargin at screen 0.59; set tmargin at screen 0.93
        set logscale x; set format x "10^{%T}"; set xtics 100 font ",8"; set mxtics 10
        set ytics font ",8"
        set xrange [MUCOL_LO / 2:MUCOL_HI * 2]
        set xlabel "μ" offset 0, 0.5 font ",9"; set ylabel word(QLAB, q) offset 2.0, 0 font ",9"
        eval BARS
        set label 1 "(".word("a b c", q).")" at graph 0.95, 0.92 right font ",9" front
        set key off
        _c = word(QN, q)
        plot for [k = 1:NP] POINTS using (selp(k) ? column("mu") : NaN):(column(_c)):(column(_c."_se")) \
                 with yerrorbars pt ppt(PU[k], k) ps 0.7 lc rgb pcol(PU[k], k) notitle, \
             for [k = 1:NP] POINTS using (selp(k) ? column("mu") : NaN):(column(_c)) \
                 with points pt ppt(PU[k], k) ps 0.7 lc rgb pcol(PU[k], k), \
             ZERO using (column("mu")):(column(_c."0")):(column(_c."0_se")) with yerrorbars pt 5 ps 0.6 lc rgb "black" notitle, \
             ZERO using (column("mu")):(column(_c."0")) with points pt 5 ps 0.6 lc rgb "black"
        # (d-f) against p^beta
        reset
        set lmargin at screen PX0 + (q - 1) * (PW + PG); set rmargin at screen PX0 + (q - 1) * (PW + PG) + PW
        set bmargin at screen 0.10; set tmargin at screen 0.47
        set xrange [-0.09 * XMX[q]:XMX[q]]
        set xtics 0, XTS[q] font ",8"; set ytics font ",8"; set mxtics 2
        set xlabel proot(betalab(BX[q])) offset 0, 0.5 font ",9"; set ylabel word(QLAB, q) offset 2.0, 0 font ",9"
        eval BARS
        set label 1 "(".word("d e f", q).")" at graph 0.05, 0.92 font ",9" front
        set key off
        set palette defined (0 "#0000ff", 0.5 "#80a080", 1 "#ff0000")
        set cbrange [log10(MUCOL_LO):log10(MUCOL_HI)]
        if (q == 3) {
            set colorbox user origin screen PX0 + 2 * (PW + PG) + PW + 0.01, 0.10 size screen 0.01, 0.37
            set cblabel "log_{10} μ" offset -1.2, 0 font ",8"; set cbtics 1 offset -0.7, 0 font ",7"
        } else { unset colorbox }
        _c = word(QN, q)
        plot for [i = 1:NM] X0[(q - 1) * NM + i] + XA[(q - 1) * NM + i] * \
                 (x >= 0 ? x**(XB[(q - 1) * NM + i] / BX[q]) : NaN) with lines lw 0.8 lc rgb mucol(MU[i]), \
             for [k = 1:NP] POINTS using (selp(k) ? column("p_target")**BX[q] : NaN):(column(_c)):(column(_c."_se")):(cbval(column("mu"))) \
                 with yerrorbars pt ppt(PU[k], k) ps 0.55 lc palette, \
             for [k = 1:NP] POINTS using (selp(k) ? column("p_target")**BX[q] : NaN):(column(_c)):(cbval(column("mu"))) \
                 with points pt ppt(PU[k], k) ps 0.55 lc palette, \
             ZERO using (0):(column(_c."0")):(column(_c."0_se")) with yerrorbars pt 5 ps 0.5 lc rgb "black", \
             ZERO using (0):(column(_c."0")) with points pt 5 ps 0.5 lc rgb "black"
    }
    # the pressure key, one row across the top (labels with points: the
    # key layout of gnuplot overestimates the width of enhanced text)
    reset
    set lmargin at screen 0.075; set rmargin at screen 0.935
    set bmargin at screen 0.955; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    # centred: the "p/(E<d>) =" label (about 0.08 wide) left of KX, then NP
    # entries 0.11 apart and the last, wider one
    KX = 0.5 - (0.08 + 0.11 * NP + 0.16) / 2 + 0.08
    set label 1 PNAME." =" at screen KX, 0.975 right font ",8"
    do for [k = 1:NP] {
        set label 100 + k plab(PU[k]) at screen KX + 0.02 + (k - 1) * 0.11, 0.975 left font ",8" \
            point pt ppt(PU[k], k) ps 0.7 lc rgb pcol(PU[k], k) offset 1.0, 0
    }
    set label 99 "0 (extrapolated)" at screen KX + 0.02 + NP * 0.11, 0.975 left font ",8" \
        point pt 5 ps 0.6 lc rgb "black" offset 1.0, 0
    plot NaN notitle
    unset multiplot
    set output
}
