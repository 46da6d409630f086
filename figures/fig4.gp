# fig4.gp — Fig. 4 of Shundyak, van Hecke & van Saarloos, PRE 75, 010301(R):
# the friction scaling of the zero-pressure contact number z and packing
# fraction phi_+R (log-log panels):
#   (a) z00 - z against mu            (exponent a; paper 0.70[10])
#   (b) phi00 - phi_+R against mu      (exponent b; paper 0.77[10])
#   (c) z00 - z against phi00 - phi_+R (exponent c; paper 0.91[10])
#   (d) z - zinf against phi_+R - phiinf, large mu (exponent e; paper 1.7[2])
# z and phi_+R are the p -> 0 values z0, phi_pR0 of zero.tsv; the limits and
# exponents come from muscale.tsv (jam_muscale).  Filled symbols: the points
# in the fit range of jam_muscale ((a), (b): mu <= small_mu_max; (c): mu <=
# c_mu_max; (d): large_mu_min <= mu < plateau_mu_min; zinf, phiinf are means
# over mu >= plateau_mu_min); open symbols: the rest.  Full line: the fitted
# law amp * x^exponent (exponent and its standard error in the key), drawn
# over the fit range.  Dashed grey: the paper's exponent, through the
# geometric mean of the filled points.  Points whose difference is <= 0
# cannot appear on a log axis and are left out.  Each panel's title gives
# the fitted and the paper's exponent, one key row at the top says what the
# symbols and lines are (outside the panels: a key inside would touch the
# data or the lines in some scene); the axes reach a little beyond every
# point, error bar (a lower end down to a quarter of its value) and line.
# All values are p -> 0 limits (p in units of E<d>).
#
# usage:  gnuplot -c figures/fig4.gp OUTBASE ZERO.tsv MUSCALE.tsv
#   OUTBASE      writes OUTBASE.pdf and OUTBASE.png
#   ZERO.tsv     zero.tsv (FORMATS.md §5): mu z0 z0_se phi_pR0 phi_pR0_se
#   MUSCALE.tsv  muscale.tsv (FORMATS.md §6), one row: z00 a a_se phi00 b
#                b_se c c_se zinf phiinf e e_se small_mu_max large_mu_min
#                and jam_muscale's additions c_mu_max plateau_mu_min a_amp
#                b_amp c_amp e_amp
# Error bars: z0_se, phi_pR0_se (a NaN error drops only the bar).
# Needs figures/common.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c fig4.gp OUTBASE ZERO.tsv MUSCALE.tsv"; exit status 2 }
OUTBASE = ARG1; ZERO = ARG2; MUSCALE = ARG3
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

# The one row of muscale.tsv, read by column index: a law the scene cannot
# fit is NaN there, and column() would drop the whole row.
MSN = "z00 zinf phi00 phiinf a a_se b b_se c c_se e e_se small_mu_max large_mu_min c_mu_max plateau_mu_min a_amp b_amp c_amp e_amp"
call FIGDIR."header.gp" MUSCALE MSN
array MSV[words(MSN)]
do for [w = 1:words(MSN)] { MSV[w] = NaN }
stats MUSCALE every ::0::0 using (_i = 0, sum [w = 1:words(MSN)] (MSV[w] = vcol(word(MSN, w)), 0)) nooutput
Z00 = MSV[1]; ZINF = MSV[2]; PHI00 = MSV[3]; PHIINF = MSV[4]
EA = MSV[5]; EA_SE = MSV[6]; EB = MSV[7]; EB_SE = MSV[8]; EC = MSV[9]; EC_SE = MSV[10]
EE = MSV[11]; EE_SE = MSV[12]; SMALLMAX = MSV[13]; LARGEMIN = MSV[14]; CMAX = MSV[15]
PLATMIN = MSV[16]; AA = MSV[17]; AB = MSV[18]; AC = MSV[19]; AE = MSV[20]
call FIGDIR."header.gp" ZERO "mu z0 z0_se phi_pR0 phi_pR0_se"
PAPER_A = 0.70; PAPER_B = 0.77; PAPER_C = 0.91; PAPER_E = 1.7

# per panel q: x, y of a zero.tsv row, and whether it is in the fit range
px(q) = q == 1 || q == 2 ? column("mu") : q == 3 ? PHI00 - column("phi_pR0") : column("phi_pR0") - PHIINF
py(q) = q == 1 || q == 3 ? Z00 - column("z0") : q == 2 ? PHI00 - column("phi_pR0") : column("z0") - ZINF
pex(q) = q == 3 ? column("phi_pR0_se") : q == 4 ? column("phi_pR0_se") : 0
pey(q) = q == 2 ? column("phi_pR0_se") : column("z0_se")
# the same, NaN-safe (vcol: a "nan" error must not drop the row from stats)
pexv(q) = q >= 3 ? vcol("phi_pR0_se") : 0
peyv(q) = q == 2 ? vcol("phi_pR0_se") : vcol("z0_se")
infit(q) = q <= 2 ? column("mu") <= SMALLMAX * (1 + 1e-9) : \
           q == 3 ? column("mu") <= CMAX * (1 + 1e-9) : \
           column("mu") >= LARGEMIN * (1 - 1e-9) && column("mu") < PLATMIN * (1 - 1e-9)
pos(v) = v > 0 ? v : NaN
array EXP[4]; array EXPSE[4]; array PAPER[4]; array AMP[4]; array NFIT[4]; array NPTS[4]
EXP[1] = EA; EXP[2] = EB; EXP[3] = EC; EXP[4] = EE
EXPSE[1] = EA_SE; EXPSE[2] = EB_SE; EXPSE[3] = EC_SE; EXPSE[4] = EE_SE
PAPER[1] = PAPER_A; PAPER[2] = PAPER_B; PAPER[3] = PAPER_C; PAPER[4] = PAPER_E
AMP[1] = AA; AMP[2] = AB; AMP[3] = AC; AMP[4] = AE
# geometric centre of the fit-range points, the anchor of both lines
array LX[4]; array LY[4]; array XLO[4]; array XHI[4]
# the axis ranges: every point and bar drawn (AX*, AY*), then the lines
array AXLO[4]; array AXHI[4]; array AYLO[4]; array AYHI[4]
se0(v) = (v == v && v > 0 ? v : 0)
lo(a, b) = (b == b && b > 0 && b < a) ? b : a
hi(a, b) = (b == b && b > a) ? b : a
do for [q = 1:4] {
    NFIT[q] = 0; NPTS[q] = 0; LX[q] = 0; LY[q] = 0; XLO[q] = 1e300; XHI[q] = 0
    AXLO[q] = 1e300; AXHI[q] = 0; AYLO[q] = 1e300; AYHI[q] = 0
    stats ZERO using (_x = px(q), _y = py(q), NPTS[q] = NPTS[q] + (_x > 0 && _y > 0), \
        (infit(q) && _x > 0 && _y > 0) ? (NFIT[q] = NFIT[q] + 1, LX[q] = LX[q] + log(_x), LY[q] = LY[q] + log(_y), \
            XLO[q] = (_x < XLO[q] ? _x : XLO[q]), XHI[q] = (_x > XHI[q] ? _x : XHI[q]), 0) : 0, \
        (_x > 0 && _y > 0) ? (_ex = se0(pexv(q)), _ey = se0(peyv(q)), \
            AXLO[q] = lo(AXLO[q], _x - _ex > _x / 4 ? _x - _ex : _x / 4), AXHI[q] = hi(AXHI[q], _x + _ex), \
            AYLO[q] = lo(AYLO[q], _y - _ey > _y / 4 ? _y - _ey : _y / 4), AYHI[q] = hi(AYHI[q], _y + _ey), 0) : 0) nooutput
    if (NFIT[q] > 0) { LX[q] = exp(LX[q] / NFIT[q]); LY[q] = exp(LY[q] / NFIT[q]) }
}
inrange(q, x) = NFIT[q] > 0 && x >= XLO[q] / 1.5 && x <= XHI[q] * 1.5
fitline(q, x) = (inrange(q, x) && EXP[q] == EXP[q] && AMP[q] == AMP[q]) ? AMP[q] * x**EXP[q] : NaN
line(q, x, k) = (inrange(q, x) && k == k) ? LY[q] * (x / LX[q])**k : NaN
# the lines' ends are in range too; then a margin of 6% of the span in
# decades (at least 0.08 decade) on each side
do for [q = 1:4] {
    if (NFIT[q] > 0) {
        do for [_e = 1:2] {
            _x = (_e == 1 ? XLO[q] / 1.5 : XHI[q] * 1.5)
            AXLO[q] = lo(AXLO[q], _x); AXHI[q] = hi(AXHI[q], _x)
            AYLO[q] = lo(AYLO[q], fitline(q, _x)); AYHI[q] = hi(AYHI[q], fitline(q, _x))
            AYLO[q] = lo(AYLO[q], line(q, _x, PAPER[q])); AYHI[q] = hi(AYHI[q], line(q, _x, PAPER[q]))
        }
    }
    if (NPTS[q] > 0) {
        _s = log10(AXHI[q] / AXLO[q]); _m = 10**(_s * 0.06 > 0.08 ? _s * 0.06 : 0.08)
        AXLO[q] = AXLO[q] / _m; AXHI[q] = AXHI[q] * _m
        _s = log10(AYHI[q] / AYLO[q]); _m = 10**(_s * 0.06 > 0.08 ? _s * 0.06 : 0.08)
        AYLO[q] = AYLO[q] / _m; AYHI[q] = AYHI[q] * _m
    }
}

XL = "μ μ φ_{+R}^{0,0} − φ_{+R} φ_{+R} − φ_{+R}^{∞,0}"
YL1 = "z^{0,0} − z"; YL2 = "φ_{+R}^{0,0} − φ_{+R}"; YL3 = "z^{0,0} − z"; YL4 = "z − z^{∞,0}"
ENAME = "a b c e"

ttl(q) = "(".word("a b c d", q).") ".(EXP[q] == EXP[q] ? \
    sprintf("%s = %.2f ± %.2f (paper %.2f)", word(ENAME, q), EXP[q], EXPSE[q], PAPER[q]) : \
    sprintf("%s not determined (paper %.2f)", word(ENAME, q), PAPER[q]))

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(6.4, 5.7) : term_png(6.4, 5.7))
    set multiplot
    do for [q = 1:4] {
        reset
        _col = (q - 1) % 2; _row = (q - 1) / 2
        set lmargin at screen 0.13 + _col * 0.48; set rmargin at screen 0.13 + _col * 0.48 + 0.35
        set bmargin at screen 0.09 + (1 - _row) * 0.46; set tmargin at screen 0.09 + (1 - _row) * 0.46 + 0.33
        set logscale xy
        set format x "10^{%T}"; set format y "10^{%T}"
        set tics font ",8"; set mxtics 10; set mytics 10
        # seven decades of mu: smaller labels, or they touch
        if (q <= 2) { set xtics font ",7" }
        set xlabel (q <= 2 ? "μ" : q == 3 ? "φ_{+R}^{0,0} − φ_{+R}" : "φ_{+R} − φ_{+R}^{∞,0}") offset 0, 0.5 font ",9"
        set ylabel (q == 1 ? YL1 : q == 2 ? YL2 : q == 3 ? YL3 : YL4) offset 1.2, 0 font ",9"
        set label 1 ttl(q) at graph 0, 1.05 left font ",8"
        if (NPTS[q] > 0) { set xrange [AXLO[q]:AXHI[q]]; set yrange [AYLO[q]:AYHI[q]] }
        set key off
        eval BARS
        set samples 200
        if (NPTS[q] == 0) {
            # nothing to draw on log axes: the limits were not determined or
            # no deviation is positive (e.g. a scene without small or large mu)
            set xrange [1e-3:1]; set yrange [1e-3:1]
            set label 2 "not determined\n(μ range of the scene)" at graph 0.5, 0.5 center font ",8"
            plot NaN notitle
        } else { if (q <= 2) {
            plot ZERO using (px(q)):(pos(py(q))):(pey(q)) with yerrorbars ps 0 lc rgb "#444444" notitle, \
                 ZERO using (infit(q) ? px(q) : NaN):(pos(py(q))) with points pt 7 ps 0.6 lc rgb "black" notitle, \
                 ZERO using (infit(q) ? NaN : px(q)):(pos(py(q))) with points pt 6 ps 0.6 lc rgb "black" notitle, \
                 fitline(q, x) with lines lw 1.2 lc rgb "#d55e00" notitle, \
                 line(q, x, PAPER[q]) with lines lw 1 dt 2 lc rgb "#777777" notitle
        } else {
            plot ZERO using (pos(px(q))):(pos(py(q))):(pex(q)):(pey(q)) with xyerrorbars ps 0 lc rgb "#444444" notitle, \
                 ZERO using (infit(q) ? pos(px(q)) : NaN):(pos(py(q))) with points pt 7 ps 0.6 lc rgb "black" notitle, \
                 ZERO using (infit(q) ? NaN : pos(px(q))):(pos(py(q))) with points pt 6 ps 0.6 lc rgb "black" notitle, \
                 fitline(q, x) with lines lw 1.2 lc rgb "#d55e00" notitle, \
                 line(q, x, PAPER[q]) with lines lw 1 dt 2 lc rgb "#777777" notitle
        } }
    }
    # the key, one row across the top (drawn by hand: symbols and line
    # samples at fixed places)
    reset
    set lmargin at screen 0.02; set rmargin at screen 0.98
    set bmargin at screen 0.945; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    KY = 0.968
    set label 1 "fit range" at screen 0.08, KY left font ",8" point pt 7 ps 0.6 lc rgb "black" offset 1.0, 0
    set label 2 "other μ" at screen 0.25, KY left font ",8" point pt 6 ps 0.6 lc rgb "black" offset 1.0, 0
    set arrow 1 from screen 0.40, KY to screen 0.45, KY nohead lw 1.2 lc rgb "#d55e00"
    set label 3 "fitted law" at screen 0.46, KY left font ",8"
    set arrow 2 from screen 0.62, KY to screen 0.67, KY nohead lw 1 dt 2 lc rgb "#777777"
    set label 4 "paper's exponent" at screen 0.68, KY left font ",8"
    set label 5 "all values extrapolated to ".PNAME." → 0" at screen 0.5, KY - 0.032 center font ",8"
    plot NaN notitle
    unset multiplot
    set output
}
