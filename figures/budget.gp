# budget.gp — accuracy against cost (`make budget`, pipeline/budget.mk):
# the total error sqrt(stat^2 + sys^2) of a headline against the CPU-hours
# of the paper grid at K = 1..30 realizations, one curve per way to spend
# the CPU (jam_budget --curves, src/studies/budget.h): more realizations at the
# default settings, a default setting replaced by its reference, or another
# setting of a knob; the paper's error bar t as a horizontal line.
#   (a) z^{0,0} (headline z00)   (b) n_m at small mu (n_m_small_mu)
# Log-log; symbols at K = 1, 3, 10, 30.
#
# usage:  gnuplot -c figures/budget.gp OUTBASE CURVES.tsv
#   OUTBASE     writes OUTBASE.pdf and OUTBASE.png
#   CURVES.tsv  jam_budget --curves: columns headline way K cpu_h total t,
#               one block of rows per (headline, way)
# Needs figures/common.gp next to this script.
if (ARGC < 2) { print "usage: gnuplot -c budget.gp OUTBASE CURVES.tsv"; exit status 2 }
OUTBASE = ARG1; CURVES = ARG2
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

# the ways, in order of first appearance
stats CURVES using (1) nooutput
NR = STATS_records
array _w[NR > 0 ? NR : 1]
_i = 0
stats CURVES using (_i = _i + 1, _w[_i] = stringcolumn("way"), 0) nooutput
NW = 0; array WAY[NR > 0 ? NR : 1]
do for [i = 1:NR] {
    _new = 1
    do for [j = 1:NW] { if (WAY[j] eq _w[i]) { _new = 0 } }
    if (_new) { NW = NW + 1; WAY[NW] = _w[i] }
}
WCOL = "#000000 #0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #8b4513"
wcol(k) = word(WCOL, (k - 1) % 8 + 1)
wdt(k) = (k - 1) % 4 + 1
wpt(k) = int(word("7 5 9 11 13 4 6 8", (k - 1) % 8 + 1))
wlab(s) = s eq "realizations" ? "realizations, defaults" : s

HEAD = "z00 n_m_small_mu"
hlab(h) = h == 1 ? "z^{0,0}" : "n_m (small μ)"
sel(h, k) = stringcolumn("headline") eq word(HEAD, h) && stringcolumn("way") eq WAY[k]
mark(K) = K == 1 || K == 3 || K == 10 || K == 30

# shared x range, per-panel y range (both ends a factor beyond the data and t)
stats CURVES using (column("cpu_h")) nooutput
XLO = STATS_min / 1.5; XHI = STATS_max * 1.5
array YLO[2]; array YHI[2]
do for [h = 1:2] {
    _m = 1e300; _M = 0
    stats CURVES using (_hit = stringcolumn("headline") eq word(HEAD, h), \
        _v = column("total"), _m = (_hit && _v > 0 && _v < _m) ? _v : _m, _M = (_hit && _v > _M) ? _v : _M, \
        _t = column("t"), _m = (_hit && _t < _m) ? _t : _m, _M = (_hit && _t > _M) ? _t : _M, 0) nooutput
    YLO[h] = (_m < 1e300 ? _m / 1.6 : 1e-3); YHI[h] = (_M > 0 ? _M * 1.6 : 1)
}

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(7.0, 3.6) : term_png(7.0, 3.6))
    set multiplot
    PW = 0.365; PX0 = 0.11; PG = 0.12
    do for [h = 1:2] {
        reset
        set datafile separator "\t"
        set lmargin at screen PX0 + (h - 1) * (PW + PG); set rmargin at screen PX0 + (h - 1) * (PW + PG) + PW
        set bmargin at screen 0.40; set tmargin at screen 0.91
        set logscale xy; set xrange [XLO:XHI]; set yrange [YLO[h]:YHI[h]]
        set mxtics 10; set xtics font ",8"; set ytics font ",8"
        set xlabel "CPU-hours of the paper grid" offset 0, 0.4 font ",9"
        set ylabel "total error" offset 0.6, 0 font ",9"
        set label 1 "(".word("a b", h).") ".hlab(h) at graph 0, 1.05 left font ",9"
        set key off
        plot CURVES using (stringcolumn("headline") eq word(HEAD, h) ? column("cpu_h") : NaN):(column("t")) \
                 with lines dt 2 lw 1 lc rgb "#777777" notitle, \
             for [k = 1:NW] CURVES using (sel(h, k) ? column("cpu_h") : NaN):(column("total")) \
                 with lines dt wdt(k) lw 1 lc rgb wcol(k) notitle, \
             for [k = 1:NW] CURVES using (sel(h, k) && mark(column("K")) ? column("cpu_h") : NaN):(column("total")) \
                 with points pt wpt(k) ps 0.6 lc rgb wcol(k) notitle
    }
    # the key under the panels, three entries a row: one per way, then the
    # error bar (drawn by hand: gnuplot's own key takes one column here)
    reset
    set lmargin at screen 0.05; set rmargin at screen 0.98
    set bmargin at screen 0.01; set tmargin at screen 0.24
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    do for [k = 1:NW + 1] {
        KX = 0.06 + ((k - 1) % 3) * 0.31; KY = 0.20 - int((k - 1) / 3) * 0.065
        if (k <= NW) {
            set arrow 10 + k from screen KX, KY to screen KX + 0.045, KY nohead dt wdt(k) lw 1 lc rgb wcol(k)
            set label 40 + k "" at screen KX + 0.0225, KY point pt wpt(k) ps 0.6 lc rgb wcol(k)
            set label 70 + k wlab(WAY[k]) at screen KX + 0.055, KY left font ",8" noenhanced
        } else {
            set arrow 10 + k from screen KX, KY to screen KX + 0.045, KY nohead dt 2 lw 1 lc rgb "#777777"
            set label 70 + k "the paper's error bar t" at screen KX + 0.055, KY left font ",8"
        }
    }
    plot NaN notitle
    unset multiplot
    set output
}
