# header.gp — `call "header.gp" FILE ["NAME NAME ..."]`: read the header row
# of a TSV table (docs/FORMATS.md layout) into HDR[1..NHDR], so that
# cix(name) (column index, 0 if absent) and vcol(name) (its value in a using
# expression; NaN for a "nan" entry instead of dropping the whole row, which
# is what column(name) does) work on it (both defined in common.gp).  With
# the optional list of names, a missing column is an error: the script stops
# with a message naming the file and the column, exit status 3.
# Helper of figures/fig*.gp; expects common.gp to be loaded.
array HDR[200]
NHDR = 0
do for [_k = 1:200] {
    _h = ""
    stats ARG1 every ::0::0 using (_h = columnhead(_k), 0) nooutput
    if (_h ne "") { HDR[_k] = _h; NHDR = _k }
}
if (NHDR == 0) { print sprintf("%s: no header row or no data row", ARG1); exit status 3 }
if (ARGC >= 2) {
    do for [_w = 1:words(ARG2)] {
        if (cix(word(ARG2, _w)) == 0) {
            print sprintf("%s: required column '%s' is missing", ARG1, word(ARG2, _w))
            exit status 3
        }
    }
}
