# marginal.gp — the marginal-line study (`make marginal`, pipeline/marginal.mk):
# the distance to the generalised isostaticity line d = z - 3 - n_m of every
# protocol variant, under three counts of the fully mobilised contacts:
# m >= 1 - 1e-6 (the counted rule, filled circles), m >= 1 - 1e-2 (open
# squares) and the jump of C(m) extrapolated from 0.2 <= m <= 0.9 (open
# triangles).  One panel per (p, mu) of the screen (N = 500); the marginal
# line is d = 0 (grey band: the verdict's +-0.05).  Error bars: standard
# errors over realizations.
#
# usage:  gnuplot -c figures/marginal.gp OUTBASE MARGINAL.tsv "SCENE..." "MU..." "P..."
#   MARGINAL.tsv  pipeline/marginal_table.sh's table (columns scene mu
#                 p_target d_e1e-6 d_e1e-2 d_jump and their _se)
#   SCENE...      the scenes on the x axis, in order (without "marginal_")
#   MU..., P...   the panels' friction coefficients and pressures
# Needs figures/common.gp next to this script.
if (ARGC < 5) { print "usage: gnuplot -c marginal.gp OUTBASE MARGINAL.tsv SCENES MUS PS"; exit status 2 }
OUTBASE = ARG1; MT = ARG2; SCENES = ARG3; MUS = ARG4; PS = ARG5
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

NS = words(SCENES); NMU = words(MUS); NPP = words(PS)
# the x position of a scene: its place in SCENES (NaN: not drawn)
_xof(s, k) = k > NS ? NaN : (("marginal_".word(SCENES, k)) eq s ? k : _xof(s, k + 1))
xof(s) = _xof(s, 1)
# a rule's value where the row is the panel's point, else NaN
atv(mu, p, col) = (near(column("mu"), mu) && near(column("p_target"), p)) ? column(col) : NaN

do for [_t = 1:2] {
    if (_t == 1) { eval term_pdf(3.2 * NMU + 0.6, 2.5 * NPP + 0.7) } else { eval term_png(3.2 * NMU + 0.6, 2.5 * NPP + 0.7) }
    set multiplot layout NPP, NMU margins 0.07, 0.99, 0.17, 0.95 spacing 0.07, 0.2
    do for [_ip = 1:NPP] {
        do for [_im = 1:NMU] {
            eval 'mu = '.word(MUS, _im); eval 'p = '.word(PS, _ip)   # (a string '1e-3' does not convert)
            set title sprintf("μ = %s, p = %s E⟨d⟩", mulab(mu), plab(p)) offset 0, -0.4
            set xrange [0.4:NS + 0.6]
            set xtics () rotate by 35 right font ",7" noenhanced
            do for [_k = 1:NS] { eval sprintf('set xtics add ("%s" %d)', word(SCENES, _k), _k) }
            set ylabel (_im == 1 ? "d" : "")
            set yrange [*:*]
            unset key
            unset label
            # the key, as coloured text under the panels (once, with the last panel)
            if (_ip == NPP && _im == NMU) {
                set label 1 "● ε = 10^{-6} (counted)" at screen 0.25, 0.025 center tc rgb "#0072b2"
                set label 2 "□ ε = 10^{-2}" at screen 0.5, 0.025 center tc rgb "#d55e00"
                set label 3 "△ jump of C(m)" at screen 0.75, 0.025 center tc rgb "#009e73"
            }
            set grid ytics lc rgb "#dddddd"
            set style fill transparent solid 0.25 noborder
            plot \
                '+' using 1:(-0.05):(0.05) with filledcurves lc rgb "#999999" notitle, \
                0 with lines lc rgb "#666666" dt 2 notitle, \
                MT using (xof(strcol("scene")) - 0.18):(atv(mu, p, "d_e1e-6")):(atv(mu, p, "d_e1e-6_se")) \
                    with yerrorbars pt 7 ps 0.8 lc rgb "#0072b2" title "ε=10^{-6} (counted)", \
                MT using (xof(strcol("scene"))):(atv(mu, p, "d_e1e-2")):(atv(mu, p, "d_e1e-2_se")) \
                    with yerrorbars pt 4 ps 0.8 lc rgb "#d55e00" title "ε=10^{-2}", \
                MT using (xof(strcol("scene")) + 0.18):(atv(mu, p, "d_jump")):(atv(mu, p, "d_jump_se")) \
                    with yerrorbars pt 8 ps 0.8 lc rgb "#009e73" title "jump"
        }
    }
    unset multiplot
    set output
}
