# packing.gp — a picture of one packing: the disks to scale, the force
# network as segments between centres with line width proportional to F_n,
# the fully mobilised contacts (m >= 1 - eps) in another colour, and the
# rattlers filled.  Periodic images of the disks near the edges are drawn
# pale, so segments that leave the box (drawn towards the minimum image)
# end on a disk; the box is the dashed square.  The title (from make
# packing: mu, p in units of E<d>, realization) is the optional 4th argument.
#
# usage:  gnuplot -c figures/packing.gp OUTBASE DISKS.tsv CONTACTS.tsv [TITLE]
#   OUTBASE       writes OUTBASE.pdf and OUTBASE.png
#   DISKS.tsv     from jam_packing_tsv --disks: columns x y r rattler box
#   CONTACTS.tsv  from jam_packing_tsv --contacts: columns x1 y1 x2 y2
#                 fn_norm mobilised network
#   TITLE         optional title (e.g. "μ = 0.01, p = 2×10^{-5}")
# Needs figures/common.gp next to this script.
if (ARGC < 3) { print "usage: gnuplot -c packing.gp OUTBASE DISKS.tsv CONTACTS.tsv [TITLE]"; exit status 2 }
OUTBASE = ARG1; DISKS = ARG2; CONTACTS = ARG3
TITLE = (ARGC >= 4) ? ARG4 : ""
_d = ARG0; _k = 0; do for [_i = 1:strlen(_d)] { if (_d[_i:_i] eq "/") { _k = _i } }
FIGDIR = (_k > 0 ? _d[1:_k] : "./")
load FIGDIR."common.gp"

stats DISKS using (column("box")) nooutput
L = STATS_max
stats DISKS using (column("r")) nooutput
RMAX = STATS_max; NDISK = STATS_records
M = 1.2 * RMAX                                    # margin around the box
# Line width: proportional to F_n/<F_n>, in bins of 0.25 (capped at 8 <F_n>).
NB = 32; BW = 0.25
# width of a mean force: thinner for larger packings drawn at the same size
LWMEAN = 1.6 * (NDISK > 64 ? (64.0 / NDISK)**0.35 : 1.0)
inbin(f, b) = b < NB ? (f >= (b - 1) * BW && f < b * BW) : f >= (b - 1) * BW
bw(b) = LWMEAN * (b - 0.5) * BW
seg(b, mob) = column("network") == 1 && column("mobilised") == mob && inbin(column("fn_norm"), b)
# A disk image shifted by (sx, sy) box lengths, if it reaches into the view.
inview(x, y, r) = x + r > -M && x - r < L + M && y + r > -M && y - r < L + M
imgx(sx, sy) = (_x = column("x") + sx * L, _y = column("y") + sy * L, inview(_x, _y, column("r")) ? _x : NaN)

do for [pass = 1:2] {
    eval (pass == 1 ? term_pdf(6.0, 6.3) : term_png(6.0, 6.3))
    reset
    set size ratio -1
    set xrange [-M:L + M]; set yrange [-M:L + M]
    set lmargin at screen 0.08; set rmargin at screen 0.97
    set bmargin at screen 0.15; set tmargin at screen 0.93
    set xlabel "x / ⟨d⟩" offset 0, 0.5; set ylabel "y / ⟨d⟩" offset 1.5, 0
    set tics font ",8"
    if (TITLE ne "") { set title TITLE font ",10" offset 0, -0.5 }
    set object 1 rect from 0, 0 to L, L fs empty border lc rgb "#888888" dt 2 lw 0.8 front
    set style fill solid 1.0 border
    set key at screen 0.5, 0.04 center center horizontal maxrows 1 samplen 3 width -2 font ",8"
    plot \
      for [s = 0:8] DISKS using (s == 4 ? NaN : imgx(s % 3 - 1, s / 3 - 1)):(column("y") + (s / 3 - 1) * L):(column("r")) \
          with circles fs solid 1.0 border lc rgb "#e6e6e6" fc rgb "#f7f7f7" lw 0.5 notitle, \
      DISKS using (column("rattler") == 0 ? column("x") : NaN):(column("y")):(column("r")) \
          with circles fs solid 1.0 border lc rgb "#9a9a9a" fc rgb "#fbfbfb" lw 0.6 notitle, \
      DISKS using (column("rattler") == 1 ? column("x") : NaN):(column("y")):(column("r")) \
          with circles fs solid 1.0 border lc rgb "#c08000" fc rgb "#f5d58a" lw 0.6 title "rattler", \
      CONTACTS using (column("network") == 0 ? column("x1") : NaN):(column("y1")):(column("x2") - column("x1")):(column("y2") - column("y1")) \
          with vectors nohead lw 0.5 dt 3 lc rgb "#8c8c8c" notitle, \
      NaN with lines lw 1.5 dt 3 lc rgb "#8c8c8c" title "weak / rattler contact", \
      for [b = 1:NB] CONTACTS using (seg(b, 0) ? column("x1") : NaN):(column("y1")):(column("x2") - column("x1")):(column("y2") - column("y1")) \
          with vectors nohead lw bw(b) lc rgb "#1a1a1a" title (b == 4 ? "F_n (width ∝ F_n)" : ""), \
      for [b = 1:NB] CONTACTS using (seg(b, 1) ? column("x1") : NaN):(column("y1")):(column("x2") - column("x1")):(column("y2") - column("y1")) \
          with vectors nohead lw bw(b) lc rgb "#d7301f" title (b == 4 ? "fully mobilised" : "")
    set output
}
