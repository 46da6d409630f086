# protocol.gp — the protocol study (`make protocol`, pipeline/protocol.mk):
# what the inflation rate and the drag do to the packings.
#   (a) d = z - 3 - n_m, the distance to the marginal line, against omega0
#   (b) d against the drag gamma*t_c (one drag throughout)
#   (c) phi_+R against omega0
#   (d) z against omega0
# One colour per mu (one curve per mu and p), filled symbols and solid lines
# at the higher pressure, open symbols and dashed lines at the lower; the
# default protocol (omega0 = 0.06, drag 0.1) is the dotted vertical line.
# Error bars: standard errors over realizations (a NaN s.e. drops the bar).
#
# usage:  gnuplot -c figures/protocol.gp OUTBASE RATE.tsv DRAG.tsv
#   OUTBASE   writes OUTBASE.pdf and OUTBASE.png
#   RATE.tsv, DRAG.tsv   jam_protocol_table's tables (columns omega0
#             damp_final mu p_target d d_se z z_se phi_pR phi_pR_se), the
#             rows of one (mu, p) consecutive along the series
# Needs figures/common.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c protocol.gp OUTBASE RATE.tsv DRAG.tsv"; exit status 2 }
OUTBASE = ARG1; RATE = ARG2; DRAG = ARG3
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

# the curves: every distinct mu and p of the rate table, in the table's
# (ascending) order, kept as numbers (gnuplot 5.4 does not read "2e-05" back)
array MUV[64]; array PV[64]; NMU = 0; NP = 0
_seenmu(x, k) = k > NMU ? 0 : (near(MUV[k], x) ? 1 : _seenmu(x, k + 1))
_seenp(x, k) = k > NP ? 0 : (near(PV[k], x) ? 1 : _seenp(x, k + 1))
stats RATE using (_m = column("mu"), _p = column("p_target"), \
    _seenmu(_m, 1) ? 0 : (NMU = NMU + 1, MUV[NMU] = _m), \
    _seenp(_p, 1) ? 0 : (NP = NP + 1, PV[NP] = _p), 0) nooutput
MUCOL_LO = MUV[1]; MUCOL_HI = MUV[NMU]; if (MUCOL_HI <= MUCOL_LO) { MUCOL_HI = 10 * MUCOL_LO }
# the highest pressure: filled symbols, solid lines; the others open, dashed
PHI = PV[1]; do for [j = 2:NP] { if (PV[j] > PHI) { PHI = PV[j] } }
ptk(p) = near(p, PHI) ? 7 : 6
dtk(p) = near(p, PHI) ? 1 : 2
sel(m, p) = near(column("mu"), m) && near(column("p_target"), p)

OMEGA_DEF = 0.06; DRAG_DEF = 0.1
# panel q: table, x column, y column, x label, y label, default x
PT = "RATE DRAG RATE RATE"
PX = "omega0 damp_final omega0 omega0"
PY = "d d phi_pR z"
XL(q) = q == 2 ? "drag γ·t_c" : "inflation rate ω_0 t_0"
YL(q) = q <= 2 ? "d = z − 3 − n_m" : q == 3 ? "φ_{+R}" : "z"
tab(q) = word(PT, q) eq "RATE" ? RATE : DRAG
XDEF(q) = q == 2 ? DRAG_DEF : OMEGA_DEF

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(6.8, 5.6) : term_png(6.8, 5.6))
    set multiplot
    do for [q = 1:4] {
        reset
        _x0 = (q % 2 == 1 ? 0.11 : 0.60); _y0 = (q <= 2 ? 0.54 : 0.09)
        set lmargin at screen _x0; set rmargin at screen _x0 + 0.36
        set bmargin at screen _y0; set tmargin at screen _y0 + 0.33
        _t = tab(q); _xc = word(PX, q); _yc = word(PY, q)
        stats _t using (column(_xc)) nooutput
        set logscale x; set xrange [STATS_min / 1.6:STATS_max * 1.6]
        set xtics (0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1, 3) format "%g"; set mxtics 10
        set tics font ",8"
        set xlabel XL(q) offset 0, 0.4 font ",9"; set ylabel YL(q) offset 1.2, 0 font ",9"
        eval BARS
        # above the frame's top left corner: inside, it sat on the curves
        set label 1 "(".word("a b c d", q).")" at graph 0, graph 1.05 left font ",9" front
        set arrow 1 from XDEF(q), graph 0 to XDEF(q), graph 1 nohead dt 3 lw 0.8 lc rgb "#888888" back
        set key off
        plot for [i = 1:NMU] for [j = 1:NP] _t \
                 using (sel(MUV[i], PV[j]) ? column(_xc) : NaN):(column(_yc)):(column(_yc."_se")) \
                 with yerrorbars pt ptk(PV[j]) ps 0.6 lc rgb mucol(MUV[i]) notitle, \
             for [i = 1:NMU] for [j = 1:NP] _t \
                 using (sel(MUV[i], PV[j]) ? column(_xc) : NaN):(column(_yc)) \
                 with lines lw 0.8 dt dtk(PV[j]) lc rgb mucol(MUV[i]) notitle
    }
    # the key, across the top: mu by colour, p by symbol
    reset
    set lmargin at screen 0.05; set rmargin at screen 0.98
    set bmargin at screen 0.93; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    # the mu entries, then "p/(E<d>) =" (about 0.09 wide) and the pressures
    KW = 0.80 / (NMU + NP)
    do for [i = 1:NMU] {
        _m = MUV[i]
        set label 10 + i "μ = ".mulab(_m) at screen 0.06 + (i - 1) * KW, 0.96 left font ",8" \
            point pt 7 ps 0.7 lc rgb mucol(_m) offset 1.0, 0
    }
    set label 30 PNAME." =" at screen 0.06 + NMU * KW + 0.09, 0.96 right font ",8"
    do for [j = 1:NP] {
        _p = PV[j]
        set label 30 + j plab(_p) at screen 0.06 + (NMU + j - 1) * KW + 0.11, 0.96 left font ",8" \
            point pt ptk(_p) ps 0.7 lc rgb "black" offset 1.0, 0
    }
    plot NaN notitle
    unset multiplot
    set output
}
