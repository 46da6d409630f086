# damping.gp — damping sensitivity (`make damping`, pipeline/cost.mk): what
# the damping protocol does to the packings, one colour and symbol per
# variant (scene), points joined in ascending mu.
#   (a) n_m against z with the marginal line n_m = z - 3 (generalised
#       isostaticity; hyperstatic below it), as in Fig. 1 of the paper;
#       the first variant's points are labelled with mu (where n_m is not
#       near 0: the large-mu points crowd at n_m = 0)
#   (b) f_m = N_m/N_c, the fraction of network contacts at the Coulomb cap
#       (the height of the jump of C(m) at m = 1), against mu
#   (c) phi_+R against mu
#   (d) CPU seconds per packing against mu
# Error bars: s.e. over realizations (a NaN s.e. drops only the bar).
#
# usage:  gnuplot -c figures/damping.gp OUTBASE DAMPING.tsv
#   OUTBASE      writes OUTBASE.pdf and OUTBASE.png
#   DAMPING.tsv  build/damping/damping.tsv (jam_study_table damping):
#                columns variant mu z z_se n_m n_m_se f_m f_m_se phi_pR
#                phi_pR_se cpu_s cpu_s_se; one variant's rows consecutive
# Needs figures/common.gp and figures/distinct.gp next to this script.
if (ARGC < 2) { print "usage: gnuplot -c damping.gp OUTBASE DAMPING.tsv"; exit status 2 }
OUTBASE = ARG1; DAMP = ARG2
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

call FIGDIR."distinct.gp" DAMP "mu"
MULO = DV[1]; MUHI = DV[NDV > 0 ? NDV : 1]
if (MUHI <= MULO) { MUHI = MULO * 10 }

# variants, in order of first appearance
stats DAMP using (1) nooutput
NR = STATS_records
array _vall[NR > 0 ? NR : 1]
_i = 0
stats DAMP using (_i = _i + 1, _vall[_i] = stringcolumn("variant"), 0) nooutput
NV = 0; array VAR[NR > 0 ? NR : 1]
do for [i = 1:NR] {
    _new = 1
    do for [j = 1:NV] { if (VAR[j] eq _vall[i]) { _new = 0 } }
    if (_new) { NV = NV + 1; VAR[NV] = _vall[i] }
}
VCOLS = "#000000 #0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #666666"
vcol(k) = word(VCOLS, (k - 1) % 8 + 1)
vpt(k) = int(word("5 7 9 11 13 15 4 6", (k - 1) % 8 + 1))
selv(k) = stringcolumn("variant") eq VAR[k]

stats DAMP using (column("z")) nooutput
ZLO = STATS_min - 0.08; ZHI = STATS_max + 0.08
stats DAMP using (column("n_m")) nooutput
NMHI = (STATS_max > 0.5 ? STATS_max : 0.5) * 1.15
stats DAMP using (column("cpu_s")) nooutput
CLO = STATS_min / 1.5; CHI = STATS_max * 1.5
QN = "f_m phi_pR cpu_s"
qlab(q) = (q == 1 ? "f_m = N_m / N_c" : q == 2 ? "φ_{+R}" : "CPU s per packing")

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(6.5, 5.2) : term_png(6.5, 5.2))
    set multiplot
    # (a) the n_m - z plane
    reset
    set lmargin at screen 0.13; set rmargin at screen 0.46
    set bmargin at screen 0.56; set tmargin at screen 0.90
    set xrange [ZLO:ZHI]; set yrange [-0.03:NMHI]
    set xlabel "z" offset 0, 0.5 font ",9"; set ylabel "n_m" offset 1.5, 0 font ",9"
    set tics font ",8"; set mxtics 5; set mytics 5
    eval BARS
    set label 1 "(a)" at graph 0, 1.06 left font ",9" front   # above the panel: inside, it hid data points
    set label 2 "line: n_m = z − 3 (marginal);\nhyperstatic below it" at graph 0.04, 0.80 left font ",7" front
    set key off
    plot x - 3 with lines lw 1.2 lc rgb "black" notitle, \
         for [k = 1:NV] DAMP using (selv(k) ? column("z") : NaN):(column("n_m")):(column("z_se")):(column("n_m_se")) \
             with xyerrorbars pt vpt(k) ps 0.6 lc rgb vcol(k) notitle, \
         for [k = 1:NV] DAMP using (selv(k) ? column("z") : NaN):(column("n_m")) \
             with linespoints lw 0.7 pt vpt(k) ps 0.6 lc rgb vcol(k) notitle, \
         DAMP using (selv(1) && column("n_m") > 0.08 * NMHI ? column("z") : NaN):(column("n_m")):("μ=".gprintf("%g", column("mu"))) \
             with labels font ",6" offset 0, 0.8 textcolor rgb "#444444" notitle
    # (b-d) against mu
    do for [q = 1:3] {
        reset
        _c = word(QN, q)
        _x0 = (q == 2 ? 0.13 : 0.59); _y0 = (q == 1 ? 0.56 : 0.10)
        set lmargin at screen _x0; set rmargin at screen _x0 + (q == 2 ? 0.33 : 0.37)
        set bmargin at screen _y0; set tmargin at screen _y0 + 0.34
        set logscale x; set xrange [MULO / 2:MUHI * 2]; set format x "10^{%T}"; set mxtics 10
        if (q == 3) { set logscale y; set yrange [CLO:CHI] }
        set tics font ",8"
        set xlabel "μ" offset 0, 0.5 font ",9"; set ylabel qlab(q) offset (q == 2 ? 2.0 : 1.5), 0 font ",9"
        eval BARS
        set label 1 "(".word("b c d", q).")" at graph 0, 1.06 left font ",9" front
        set key off
        plot for [k = 1:NV] DAMP using (selv(k) ? column("mu") : NaN):(column(_c)):(column(_c."_se")) \
                 with yerrorbars pt vpt(k) ps 0.6 lc rgb vcol(k) notitle, \
             for [k = 1:NV] DAMP using (selv(k) ? column("mu") : NaN):(column(_c)) \
                 with linespoints lw 0.7 pt vpt(k) ps 0.6 lc rgb vcol(k) notitle
    }
    # the key, one row across the top
    reset
    set lmargin at screen 0.09; set rmargin at screen 0.96
    set bmargin at screen 0.93; set tmargin at screen 0.995
    unset border; unset tics; set xrange [0:1]; set yrange [0:1]; set key off
    KW = 0.86 / (NV > 0 ? NV : 1)
    do for [k = 1:NV] {
        set label 10 + k VAR[k] at screen 0.10 + (k - 1) * KW, 0.965 left font ",8" \
            point pt vpt(k) ps 0.6 lc rgb vcol(k) offset 1.0, 0
    }
    plot NaN notitle
    unset multiplot
    set output
}
