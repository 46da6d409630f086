# fig2.gp — Fig. 2 of Shundyak, van Hecke & van Saarloos, PRE 75, 010301(R):
# mobilisation at one pressure (the paper: p = 2e-5).
#   (a) scatter of F_t/mu against F_n (both over <F_n>) for a few mu (the
#       paper: 0.001, 0.32, 1), one small panel each, with the Coulomb cone
#       |F_t/mu| = F_n;
#   (b) the cumulative distribution C(m) of the mobilisation m = |F_t|/(mu F_n)
#       for mu = 10^0, 10^-0.5, ..., 10^-3, one colour each of a qualitative
#       palette (qcol, common.gp), the key in rows above the panel (inside,
#       the curves run through it); the pressure (in units of E<d>) is said
#       above both panels; beside it, the density P(m) on a log scale for
#       0.95 <= m < 1 (the fully mobilised bin left out): the excess just
#       below the cone, which the counting rules of docs/MODEL.md
#       ('Definitions') count or not.
#
# usage:  gnuplot -c figures/fig2.gp OUTBASE "MU:SC.tsv MU:SC.tsv ..." "MU:CM.tsv ..." [P]
#   OUTBASE  writes OUTBASE.pdf and OUTBASE.png
#   ARG2     space-separated list of MU:FILE, FILE a scatter table SC.tsv of
#            jam_aggregate (FORMATS.md §3: columns fn ft_mu); one panel each,
#            in the order given (1 to 4 entries)
#   ARG3     space-separated list of MU:FILE, FILE a C(m) table CM.tsv
#            (FORMATS.md §3: columns m C); one curve each
#   P        optional: the pressure, printed in the title (e.g. 2e-5)
# MU is the friction coefficient as a number (labels only: the tables do not
# carry it).  File names must not contain spaces.
# Needs figures/common.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c fig2.gp OUTBASE \"MU:SC.tsv ...\" \"MU:CM.tsv ...\" [P]"; exit status 2 }
OUTBASE = ARG1; SCLIST = ARG2; CMLIST = ARG3
PVAL = NaN
if (ARGC >= 4 && ARG4 ne "") { eval "PVAL = ".ARG4 }
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

# "MU:FILE" -> MU (number) and FILE
spec_mu(s) = (_c = strstrt(s, ":"), _c > 1 ? s[1:_c-1] : "nan")
spec_file(s) = (_c = strstrt(s, ":"), s[_c+1:strlen(s)])
NSC = words(SCLIST); NCM = words(CMLIST)
if (NSC < 1 || NSC > 4) { print "fig2.gp: need 1 to 4 scatter tables, got ", NSC; exit status 2 }
if (NCM < 1) { print "fig2.gp: need at least one C(m) table"; exit status 2 }
array SCMU[NSC]; array CMMU[NCM]
do for [i = 1:NSC] {
    if (strstrt(word(SCLIST, i), ":") < 2) { print "fig2.gp: expected MU:FILE, got ", word(SCLIST, i); exit status 2 }
    eval "SCMU[i] = ".spec_mu(word(SCLIST, i))
}
do for [i = 1:NCM] {
    if (strstrt(word(CMLIST, i), ":") < 2) { print "fig2.gp: expected MU:FILE, got ", word(CMLIST, i); exit status 2 }
    eval "CMMU[i] = ".spec_mu(word(CMLIST, i))
}
# Common F_n range of the scatter panels: a little beyond the 99.5% quantile
# would need sorting; the largest value capped at 4 <F_n> shows the cone well.
FNMAX = 0
do for [i = 1:NSC] {
    stats spec_file(word(SCLIST, i)) using (column("fn")) nooutput
    FNMAX = (STATS_max > FNMAX ? STATS_max : FNMAX)
}
FNMAX = (FNMAX > 4 ? 4 : FNMAX * 1.05)

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(5.0, 5.2) : term_png(5.0, 5.2))
    set multiplot
    # (a) scatter panels, side by side in the top 45%
    W = 0.82 / NSC
    do for [i = 1:NSC] {
        reset
        set lmargin at screen 0.12 + (i - 1) * W + 0.015; set rmargin at screen 0.12 + i * W - 0.015
        set bmargin at screen 0.645; set tmargin at screen 0.935
        set xrange [0:FNMAX]; set yrange [-FNMAX:FNMAX]
        set xtics 0, 1, FNMAX - 0.3 font ",8"; set ytics 1 font ",8"; set mxtics 2; set mytics 2
        set xlabel "F_n" offset 0, 0.6 font ",8"
        if (i == 1) { set ylabel "F_t / μ" offset 1.5, 0 font ",8" } else { set format y "" }
        set label 1 "μ = ".gprintf("%g", SCMU[i]) at graph 0.05, 0.92 font ",8" front
        if (i == 1) { set label 2 "(a)" at screen 0.02, 0.955 font ",10" }
        if (i == 1 && PVAL == PVAL) { set label 3 PNAME." = ".plab(PVAL) at screen 0.55, 0.972 center font ",8" }
        set key off
        plot spec_file(word(SCLIST, i)) using (column("fn")):(column("ft_mu")) \
                 with points pt 7 ps 0.12 lc rgb "#1f4e9a", \
             x with lines lw 0.8 lc rgb "#d55e00", -x with lines lw 0.8 lc rgb "#d55e00"
    }
    # (b) C(m): its key above it, KPR entries a row
    reset
    KPR = 7; KROWS = int((NCM - 1) / KPR) + 1
    BT = 0.49 - 0.028 * KROWS
    set lmargin at screen 0.12; set rmargin at screen 0.64
    set bmargin at screen 0.10; set tmargin at screen BT
    set xrange [0:1.02]; set yrange [0:1.0]
    set xtics 0.2; set ytics 0.2; set mxtics 2; set mytics 2
    set xlabel "m = |F_t| / (μ F_n)" offset 0, 0.6; set ylabel "C(m)" offset 1.2, 0
    set label 2 "(b)" at screen 0.02, 0.535 font ",10"
    if (PVAL == PVAL) { set label 3 "C(m) at ".PNAME." = ".plab(PVAL) at screen 0.12, 0.535 left font ",8" }
    set label 4 "μ =" at screen 0.115, 0.503 right font ",8"
    do for [i = 1:NCM] {
        KX = 0.125 + ((i - 1) % KPR) * 0.12; KY = 0.503 - int((i - 1) / KPR) * 0.028
        set arrow 10 + i from screen KX, KY to screen KX + 0.03, KY nohead lw 1.2 lc rgb qcol(i)
        set label 40 + i mulab(CMMU[i]) at screen KX + 0.036, KY left font ",7"
    }
    set key off
    plot for [i = 1:NCM] spec_file(word(CMLIST, i)) using (column("m")):(column("C")) \
             with lines lw 1.2 lc rgb qcol(i) notitle
    # (b) near the cone: P(m) per bin (m is the bin's upper edge, so fsteps
    # draws each bin over its own width); the bin of the fully mobilised
    # contacts (m = 1, width nm_eps) is the jump itself and is left out.
    # A fixed range: empty bins have no logarithm, and the flat part and an
    # excess of a few times it fit in it.
    reset
    set lmargin at screen 0.76; set rmargin at screen 0.96
    set bmargin at screen 0.10; set tmargin at screen BT
    set xrange [0.95:1]; set logscale y; set yrange [0.1:30]
    set xtics 0.95, 0.02, 0.99 format "%.2f" font ",8"; set mxtics 2; set ytics font ",8"
    set xlabel "m" offset 0, 0.6 font ",8"
    set label 1 "P(m)" at graph 0.5, 0.92 center font ",8" front
    set key off
    plot for [i = 1:NCM] spec_file(word(CMLIST, i)) \
             using (column("m")):(column("m") < 1 ? column("P") : NaN) \
             with fsteps lw 1.0 lc rgb qcol(i)
    unset multiplot
    set output
}
