# cost.gp — accuracy against cost (`make cost`, pipeline/cost.mk): contact
# number z, mobilised contacts per particle n_m and packing fraction phi_+R
# against the mean CPU seconds per packing, one curve per series and friction
# coefficient.
#   (a-c) X (mean ± s.e. over realizations); along a curve the levels in
#         the table's order, which is increasing cost (series "tol": stopping
#         rule loose -> default -> tight, solid; series "dt": time step
#         dt_fraction 0.04 -> 0.02 -> 0.01, dashed)
#   (d-f) |X - X_ref| (filled: deviation from the series' reference level,
#         paired by realization, ± its s.e.; a bar that reaches the bottom
#         means consistent with 0) and the s.e. of X over realizations (open:
#         the statistical noise of one level), log-log; the reference rows
#         themselves (deviation 0) are left out
# Colour = mu.
#
# usage:  gnuplot -c figures/cost.gp OUTBASE COST.tsv
#   OUTBASE   writes OUTBASE.pdf and OUTBASE.png
#   COST.tsv  build/cost/cost.tsv (jam_study_table cost): columns series
#             level reference mu cpu_s X X_se dX dX_se for X in z n_m phi_pR;
#             the rows of one (series, mu) curve are consecutive
# Needs figures/common.gp and figures/distinct.gp next to this script.
if (ARGC < 2) { print "usage: gnuplot -c cost.gp OUTBASE COST.tsv"; exit status 2 }
OUTBASE = ARG1; COST = ARG2
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

call FIGDIR."distinct.gp" COST "mu"
NM = NDV; array MU[NM > 0 ? NM : 1]
do for [i = 1:NM] { MU[i] = DV[i] }
MUCOL_LO = MU[1]; MUCOL_HI = MU[NM > 0 ? NM : 1]
if (MUCOL_HI <= MUCOL_LO) { MUCOL_HI = MUCOL_LO * 10 }

# series, in order of first appearance
stats COST using (1) nooutput
NR = STATS_records
array _s[NR > 0 ? NR : 1]
_i = 0
stats COST using (_i = _i + 1, _s[_i] = stringcolumn("series"), 0) nooutput
NS = 0; array SER[NR > 0 ? NR : 1]
do for [i = 1:NR] {
    _new = 1
    do for [j = 1:NS] { if (SER[j] eq _s[i]) { _new = 0 } }
    if (_new) { NS = NS + 1; SER[NS] = _s[i] }
}
slab(s) = s eq "tol" ? "stopping rule: loose → default → tight" : \
          s eq "dt" ? "time step: dt 0.04 → 0.02 → 0.01" : s
sdt(k) = (k - 1) % 3 + 1
spt(k) = int(word("7 9 5 11", (k - 1) % 4 + 1))
sel(k, i) = stringcolumn("series") eq SER[k] && near(column("mu"), MU[i])
isref = 'stringcolumn("level") eq stringcolumn("reference")'

stats COST using (column("cpu_s")) nooutput
XLO = STATS_min / 1.4; XHI = STATS_max * 1.4

QN = "z n_m phi_pR"
QLAB = "z|n_m|φ_{+R}"
qlab(q) = (q == 1 ? "z" : q == 2 ? "n_m" : "φ_{+R}")
# bottom-panel ranges: smallest positive deviation or s.e., largest value
array YLO[3]; array YHI[3]
do for [q = 1:3] {
    _c = word(QN, q); _m = 1e300; _M = 0
    stats COST using (_dv = (@isref) ? 1e300 : abs(column("d"._c)), _m = (_dv > 0 && _dv < _m) ? _dv : _m, \
        _sv = column(_c."_se"), _m = (_sv > 0 && _sv < _m) ? _sv : _m, \
        _hv = (@isref) ? 0 : abs(column("d"._c)) + (column("d"._c."_se") > 0 ? column("d"._c."_se") : 0), \
        _M = (_hv > _M) ? _hv : _M, _M = (_sv > _M) ? _sv : _M, 0) nooutput
    YLO[q] = (_m < 1e300 ? _m / 4 : 1e-6); YHI[q] = (_M > 0 ? _M * 3 : 1)
    if (YHI[q] <= YLO[q]) { YHI[q] = YLO[q] * 100 }
}
lower(y, e, q) = (y - e > YLO[q] ? y - e : YLO[q])

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(7.5, 5.0) : term_png(7.5, 5.0))
    set multiplot
    # The y labels sit at a fixed distance YLX left of each panel, beyond the
    # widest tick label ("0.845", "10^{-10}" at font 8: about 0.06 of the
    # width): gnuplot's own placement under fixed margins put them over the
    # tick labels of (c) and (f).
    PW = 0.195; PX0 = 0.105; PG = 0.125; YLX = 0.087
    do for [q = 1:3] {
        _c = word(QN, q)
        # (a-c) values against cost
        reset
        set lmargin at screen PX0 + (q - 1) * (PW + PG); set rmargin at screen PX0 + (q - 1) * (PW + PG) + PW
        set bmargin at screen 0.56; set tmargin at screen 0.89
        set logscale x; set xrange [XLO:XHI]; set mxtics 10
        set format x ""; set ytics font ",8"
        set label 2 qlab(q) at screen PX0 + (q - 1) * (PW + PG) - YLX, 0.725 center rotate by 90 font ",9"
        eval BARS
        set label 1 "(".word("a b c", q).")" at graph 0.04, 0.92 font ",9" front
        set key off
        plot for [k = 1:NS] for [i = 1:NM] COST using (sel(k, i) ? column("cpu_s") : NaN):(column(_c)):(column(_c."_se")) \
                 with yerrorbars pt spt(k) ps 0.6 lc rgb mucol(MU[i]) notitle, \
             for [k = 1:NS] for [i = 1:NM] COST using (sel(k, i) ? column("cpu_s") : NaN):(column(_c)) \
                 with linespoints dt sdt(k) pt spt(k) ps 0.6 lw 1 lc rgb mucol(MU[i]) notitle
        # (d-f) deviation from the reference, and the noise of one level
        reset
        set lmargin at screen PX0 + (q - 1) * (PW + PG); set rmargin at screen PX0 + (q - 1) * (PW + PG) + PW
        set bmargin at screen 0.10; set tmargin at screen 0.52
        set logscale xy; set xrange [XLO:XHI]; set yrange [YLO[q]:YHI[q]]
        set mxtics 10; set format y "10^{%T}"; set xtics font ",8"; set ytics font ",8"
        set xlabel "CPU s per packing" offset 0, 0.5 font ",9"
        set label 2 "|Δ".qlab(q)."|, s.e." at screen PX0 + (q - 1) * (PW + PG) - YLX, 0.31 center rotate by 90 font ",9"
        eval BARS
        set label 1 "(".word("d e f", q).")" at graph 0.04, 0.92 font ",9" front
        set key off
        plot for [k = 1:NS] for [i = 1:NM] COST using (sel(k, i) && !(@isref) ? column("cpu_s") : NaN):(abs(column("d"._c))): \
                 (lower(abs(column("d"._c)), column("d"._c."_se"), q)):(abs(column("d"._c)) + column("d"._c."_se")) \
                 with yerrorbars pt spt(k) ps 0.6 lc rgb mucol(MU[i]) notitle, \
             for [k = 1:NS] for [i = 1:NM] COST using (sel(k, i) && !(@isref) ? column("cpu_s") : NaN):(abs(column("d"._c))) \
                 with linespoints dt sdt(k) pt spt(k) ps 0.6 lw 1 lc rgb mucol(MU[i]) notitle, \
             for [k = 1:NS] for [i = 1:NM] COST using (sel(k, i) ? column("cpu_s") : NaN):(column(_c."_se")) \
                 with points pt spt(k) - 1 ps 0.6 lc rgb mucol(MU[i]) notitle
    }
    # the key, one row across the top: series (line and symbol), then mu (colour)
    reset
    set lmargin at screen 0.075; set rmargin at screen 0.935
    set bmargin at screen 0.91; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    KX = 0.10; KS = 0.47
    do for [k = 1:NS] {
        set arrow 10 + k from screen KX + (k - 1) * KS, 0.97 to screen KX + (k - 1) * KS + 0.04, 0.97 nohead dt sdt(k) lw 1 lc rgb "black"
        set label 10 + k slab(SER[k]) at screen KX + (k - 1) * KS + 0.02, 0.97 left font ",8" \
            point pt spt(k) ps 0.6 lc rgb "black" offset 2.8, 0
    }
    do for [i = 1:NM] {
        set label 40 + i "μ = ".mulab(MU[i]) at screen KX + 0.01 + (i - 1) * 0.12, 0.928 left font ",8" \
            point pt 5 ps 0.6 lc rgb mucol(MU[i]) offset 1.0, 0
    }
    set label 90 "(d–f) filled: |X − X_{ref}|, paired by realization; open: s.e. of X" \
        at screen 0.94, 0.928 right font ",7" textcolor rgb "#444444"
    plot NaN notitle
    unset multiplot
    set output
}
