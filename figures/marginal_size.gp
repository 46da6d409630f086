# marginal_size.gp — the size series of the marginal-line study (`make
# marginal-size`, pipeline/marginal.mk): histograms of n_m per realization,
# one per scene (the default protocol blue, the literal one orange; the
# first scene's N filled, any other N an outline, dashed), under the counted rule
# m >= 1 - 1e-6 (left) and by the jump of C(m) (right).  A protocol that
# loses the cone in a few packings at once shows them as outliers of its
# histogram; one that loses it in every packing a little shows one narrow
# peak, shifted.
#
# usage:  gnuplot -c figures/marginal_size.gp OUTBASE SIZE.tsv "SCENE..." BINWIDTH
#   SIZE.tsv   pipeline/marginal_size.sh's table (columns scene converged
#              n_m_e1e-6 n_m_jump), read by column name
#   SCENE...   the scenes drawn, in the legend's order
#   BINWIDTH   the histogram's bin width in n_m
# Needs figures/common.gp next to this script.
if (ARGC < 4) { print "usage: gnuplot -c marginal_size.gp OUTBASE SIZE.tsv SCENES BINWIDTH"; exit status 2 }
OUTBASE = ARG1; ST = ARG2; SCENES = ARG3; eval 'BW = '.ARG4
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

NS = words(SCENES)
# a converged packing of scene s: its column col, else NaN (not counted)
of(s, col) = (strcol("scene") eq s && column("converged") == 1) ? column(col) : NaN
scol(s) = (strstrt(s, "literal") > 0 ? "#d55e00" : "#0072b2")
# N of a scene marginal_n<N>_<protocol>; the first scene's N filled, any other an outline
nof(s) = s[11:9 + strstrt(s[11:*], "_")]
first(s) = (nof(s) eq nof(word(SCENES, 1)))
slab(s) = s[10:*]
set datafile separator "\t"
set datafile missing "nan"

do for [_t = 1:2] {
    if (_t == 1) { eval term_pdf(7.0, 2.8) } else { eval term_png(7.0, 2.8) }
    set multiplot layout 1, 2 margins 0.08, 0.97, 0.16, 0.84 spacing 0.08, 0.1
    do for [_r = 1:2] {
        col = (_r == 1 ? "n_m_e1e-6" : "n_m_jump")
        set title (_r == 1 ? "n_m, m ≥ 1 − 10^{-6} (counted)" : "n_m from the jump of C(m)")
        set xlabel "n_m per packing"
        set ylabel (_r == 1 ? "packings" : "")
        set xrange [*:*]
        set xtics 0.1   # (the jump's narrow range crowds gnuplot's own choice)
        set yrange [0:*]
        set offsets 0, 0, 1, 0   # a count above the tallest bin
        set key top left font ",7" noenhanced
        set grid ytics lc rgb "#dddddd"
        plot for [_k = 1:NS] ST using (of(word(SCENES, _k), col)):(1) bins binwidth=BW with boxes \
             lw 1.2 dt 1 + !first(word(SCENES, _k)) lc rgb scol(word(SCENES, _k)) \
             fs transparent solid (first(word(SCENES, _k)) ? 0.35 : 0) border lc rgb scol(word(SCENES, _k)) \
             title slab(word(SCENES, _k))
    }
    unset multiplot
}
