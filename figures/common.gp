# common.gp — settings shared by figures/fig*.gp and figures/packing.gp.
# Loaded by each script (from the script's own directory) right after it has
# set OUTBASE; not meant to be run alone.  Make should list it (and
# figures/distinct.gp) as a prerequisite of every figure.
#
# Provides
#   term_pdf(w,h), term_png(w,h)   command strings (sizes in inches) to eval;
#                                  each script draws twice: OUTBASE.pdf, .png
#   ppt(p,k), pcol(p,k)            point type / colour of pressure p (k: rank
#                                  of p among the scene's pressures, for
#                                  pressures the paper does not use)
#   plab(p), mulab(mu)             "2×10^{-5}", "10^{-0.5}" (enhanced text)
#   mucol(mu)                      colour of a friction coefficient (log scale,
#                                  MUCOL_LO blue .. MUCOL_HI red)
#   near(a,b)                      a and b equal up to 1e-6 relative
#   qcol(k)                        colour k of a qualitative palette (curves
#                                  that must be told apart, with a key)
#   PNAME, proot(b)                "p/(E⟨d⟩)", "(p/E⟨d⟩)^{b}": the pressure
#                                  named with its unit (docs/MODEL.md)
#   BARS                           `eval BARS` after each reset: solid
#                                  error bars (see there)
#   nicestep(r)                    1, 2 or 5 × 10^k, the first >= r
#   cix(name), vcol(name)          column index / NaN-safe value, after
#                                  `call "header.gp" FILE` (see there)
# Inputs are TSV tables of docs/FORMATS.md: '#' lines, one header row.

set datafile columnheaders
set datafile separator "\t"
set datafile commentschars "#"
set encoding utf8

# Draw PDF (vector, for the paper) and PNG (200 px per inch, for a quick look)
# from the same commands.
term_pdf(w, h) = sprintf("set terminal pdfcairo enhanced color size %gin,%gin font 'Sans,9' fontscale 0.85 linewidth 1.5 pointscale 0.9; set output '%s.pdf'", w, h, OUTBASE)
term_png(w, h) = sprintf("set terminal pngcairo enhanced color size %d,%d font 'Sans,9' fontscale 2.6 linewidth 3.5 pointscale 2.4; set output '%s.png'", int(200*w), int(200*h), OUTBASE)

near(a, b) = abs(a - b) <= 1e-6 * abs(b)
# The paper's pressures and symbols (Fig. 1 and Fig. 3 captions):
#   4e-3 open triangle down, 5e-4 open diamond, 2e-4 +, 5e-5 open square,
#   2e-5 x, 5e-6 open circle.  Any other pressure gets a symbol by rank.
pnear(p, q) = abs(log10(p / q)) < 0.15
ppt(p, k) = pnear(p, 4e-3) ? 10 : pnear(p, 5e-4) ? 12 : pnear(p, 2e-4) ? 1 : \
            pnear(p, 5e-5) ? 4 : pnear(p, 2e-5) ? 2 : pnear(p, 5e-6) ? 6 : \
            int(word("8 3 14 9 13 11", (k - 1) % 6 + 1))
PCOLORS = "#9400d3 #009e73 #56b4e9 #e69f00 #0072b2 #d55e00 #cc79a7 #666666 #f0e442"
pcol(p, k) = pnear(p, 4e-3) ? "#9400d3" : pnear(p, 5e-4) ? "#009e73" : \
             pnear(p, 2e-4) ? "#56b4e9" : pnear(p, 5e-5) ? "#e69f00" : \
             pnear(p, 2e-5) ? "#0072b2" : pnear(p, 5e-6) ? "#d55e00" : \
             word("#cc79a7 #666666 #f0e442 #8b4513", (k - 1) % 4 + 1)
plab(p) = gprintf("%.0t×10^{%T}", p)
_half(x) = floor(2 * x + 0.5) / 2.0
mulab(mu) = (abs(2 * log10(mu) - floor(2 * log10(mu) + 0.5)) < 0.02) ? \
            (abs(_half(log10(mu))) < 1e-9 ? "1" : sprintf("10^{%g}", _half(log10(mu)))) : \
            gprintf("%g", mu)
# Friction coefficients coloured from blue (MUCOL_LO) to red (MUCOL_HI) on a
# log scale; a script may narrow the range to the mu it shows.
MUCOL_LO = 1e-3; MUCOL_HI = 1e3
_mut(mu) = MUCOL_HI > MUCOL_LO ? log(mu / MUCOL_LO) / log(MUCOL_HI / MUCOL_LO) : 0.0
_clip(t) = t < 0 ? 0 : t > 1 ? 1 : t
mucol(mu) = sprintf("#%02x%02x%02x", int(255 * _clip(_mut(mu))), \
            int(160 * (1 - abs(2 * _clip(_mut(mu)) - 1))), int(255 * (1 - _clip(_mut(mu)))))

# Curves told apart by colour and a key (Fig. 2b): the Okabe-Ito palette
# without its yellow (too pale on white), ordered so that neighbouring
# entries differ in hue and lightness; it repeats after 7.
QCOLORS = "#000000 #e69f00 #56b4e9 #009e73 #d55e00 #0072b2 #cc79a7"
qcol(k) = word(QCOLORS, (k - 1) % 7 + 1)

# The pressure is in units of E⟨d⟩ (2D stress, docs/MODEL.md); every figure
# that shows p names it so.
PNAME = "p/(E⟨d⟩)"
proot(b) = "(p/E⟨d⟩)^{".b."}"

# Error bars: gnuplot 5.4 leaves a gap in a bar around its point, sized by
# the global `set pointsize` times the terminal's pointscale (2.4 in the
# PNG), not by the plot's ps, so small symbols got bars that read as
# dashed.  A tiny global pointsize closes the gap; every plot gives its own
# ps.  `reset` undoes it: eval BARS after each reset.
BARS = "set errorbars small; set pointsize 0.01"

nicestep(r) = (_e = 10**floor(log10(r)), r / _e <= 1 ? _e : r / _e <= 2 ? 2 * _e : r / _e <= 5 ? 5 * _e : 10 * _e)

# Header lookup (HDR, NHDR filled by header.gp).  vcol() reads a column by
# index with valid(), so a "nan" entry gives NaN without dropping the row.
_cix(name, k) = k > NHDR ? 0 : (HDR[k] eq name ? k : _cix(name, k + 1))
cix(name) = _cix(name, 1)
vcol(name) = (_c = cix(name), _c > 0 ? (valid(_c) ? column(_c) : NaN) : NaN)
