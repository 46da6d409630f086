# protocol_size.gp — the size series of the protocol study (`make protocol`,
# pipeline/protocol.mk): does the distance to the marginal line grow with N?
#   (a) d = z - 3 - n_m against 1/N: at the lowest pressure of the scenes
#       (open symbols, dashed) and its p -> 0 limit (jam_extrapolate's dml0,
#       filled symbols, solid)
#   (b) z against 1/N, the same way
# One colour per mu; error bars: standard errors over realizations (lowest
# p) and the p -> 0 fits' errors (zero.tsv's X0_se).
#
# usage:  gnuplot -c figures/protocol_size.gp OUTBASE SIZE.tsv SIZE_ZERO.tsv
#   OUTBASE        writes OUTBASE.pdf and OUTBASE.png
#   SIZE.tsv       jam_protocol_table's table (inv_N mu p_target d d_se z z_se)
#   SIZE_ZERO.tsv  its --zero table (inv_N mu d0 d0_se z0 z0_se)
# Needs figures/common.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c protocol_size.gp OUTBASE SIZE.tsv SIZE_ZERO.tsv"; exit status 2 }
OUTBASE = ARG1; SIZE = ARG2; ZERO = ARG3
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

# every distinct mu (in the table's ascending order) and N, kept as numbers
# (gnuplot 5.4 does not read "2e-05" back from a string)
array MUV[64]; array NV[64]; NMU = 0; NN = 0
_seenmu(x, k) = k > NMU ? 0 : (near(MUV[k], x) ? 1 : _seenmu(x, k + 1))
_seenn(x, k) = k > NN ? 0 : (near(NV[k], x) ? 1 : _seenn(x, k + 1))
stats ZERO using (_m = column("mu"), _seenmu(_m, 1) ? 0 : (NMU = NMU + 1, MUV[NMU] = _m), 0) nooutput
stats SIZE using (_n = column("N"), _seenn(_n, 1) ? 0 : (NN = NN + 1, NV[NN] = _n), 0) nooutput
MUCOL_LO = MUV[1]; MUCOL_HI = MUV[NMU]; if (MUCOL_HI <= MUCOL_LO) { MUCOL_HI = 10 * MUCOL_LO }
stats SIZE using (column("p_target")) nooutput
PLO = STATS_min
stats SIZE using (column("inv_N")) nooutput
XHI = STATS_max * 1.12
# about four tics on the 1/N axis, at 1, 2 or 5 x 10^k
_raw = XHI / 4; _mag = 10 ** floor(log10(_raw)); _r = _raw / _mag
XSTEP = (_r < 2 ? 1 : _r < 5 ? 2 : 5) * _mag

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(6.8, 3.2) : term_png(6.8, 3.2))
    set multiplot
    do for [q = 1:2] {
        reset
        _x0 = (q == 1 ? 0.10 : 0.59)
        set lmargin at screen _x0; set rmargin at screen _x0 + 0.37
        set bmargin at screen 0.15; set tmargin at screen 0.76
        _y = word("d z", q)
        set xrange [0:XHI]; set xtics XSTEP format "%g"; set mxtics 2
        # the sizes themselves on the top axis
        set x2range [0:XHI]; set x2tics () font ",7" offset 0, -0.3
        do for [k = 1:NN] { set x2tics add (sprintf("%.0f", NV[k]) 1.0 / NV[k]) }
        set label 2 "N" at graph 1.02, graph 1.06 font ",7"
        set tics font ",8"
        set xlabel "1/N" offset 0, 0.4 font ",9"
        set ylabel (q == 1 ? "d = z − 3 − n_m" : "z") offset 1.2, 0 font ",9"
        eval BARS
        set label 1 "(".word("a b", q).")" at graph 0.04, 0.92 font ",9" front
        set key off
        # a row of this mu at the lowest pressure (x and y both undefined
        # elsewhere, so that the other pressures do not widen the y range)
        at_lo(i) = near(column("mu"), MUV[i]) && near(column("p_target"), PLO)
        plot for [i = 1:NMU] ZERO using (near(column("mu"), MUV[i]) ? column("inv_N") : NaN):(column(_y."0")):(column(_y."0_se")) \
                 with yerrorbars pt 7 ps 0.6 lc rgb mucol(MUV[i]) notitle, \
             for [i = 1:NMU] ZERO using (near(column("mu"), MUV[i]) ? column("inv_N") : NaN):(column(_y."0")) \
                 with lines lw 0.8 lc rgb mucol(MUV[i]) notitle, \
             for [i = 1:NMU] SIZE using (at_lo(i) ? column("inv_N") : NaN):(at_lo(i) ? column(_y) : NaN):(column(_y."_se")) \
                 with yerrorbars pt 6 ps 0.6 lc rgb mucol(MUV[i]) notitle, \
             for [i = 1:NMU] SIZE using (at_lo(i) ? column("inv_N") : NaN):(at_lo(i) ? column(_y) : NaN) \
                 with lines lw 0.8 dt 2 lc rgb mucol(MUV[i]) notitle
    }
    reset
    set lmargin at screen 0.05; set rmargin at screen 0.98
    set bmargin at screen 0.86; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    do for [i = 1:NMU] {
        _m = MUV[i]
        set label 10 + i "μ = ".mulab(_m) at screen 0.08 + (i - 1) * 0.15, 0.93 left font ",8" \
            point pt 7 ps 0.7 lc rgb mucol(_m) offset 1.0, 0
    }
    set label 40 "filled, solid: p → 0;  open, dashed: ".PNAME." = ".plab(PLO) at screen 0.08 + NMU * 0.15 + 0.03, 0.93 left font ",8"
    plot NaN notitle
    unset multiplot
    set output
}
