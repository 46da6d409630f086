# distinct.gp — `call "distinct.gp" FILE COLUMN`: the distinct values of a
# numeric column of a TSV table (docs/FORMATS.md layout), ascending.
# Sets NDV (their number, 0 for an empty table) and array DV[NDV].  Values
# within 1e-6 relative of each other count as one (the pipeline prints %.10g).
# Helper of figures/fig*.gp; expects common.gp to be loaded.
stats ARG1 using (column(ARG2)) nooutput
_n = STATS_records
array _all[_n > 0 ? _n : 1]
_i = 0
stats ARG1 using (_i = _i + 1, _all[_i] = column(ARG2), 0) nooutput
NDV = 0
array _u[_n > 0 ? _n : 1]
do for [_i = 1:_n] {
    _new = 1
    do for [_j = 1:NDV] { if (near(_all[_i], _u[_j])) { _new = 0 } }
    if (_new) { NDV = NDV + 1; _u[NDV] = _all[_i] }
}
# insertion sort, ascending
do for [_i = 2:NDV] {
    _v = _u[_i]; _j = _i - 1
    while (_j >= 1 && _u[_j] > _v) { _u[_j + 1] = _u[_j]; _j = _j - 1 }
    _u[_j + 1] = _v
}
array DV[NDV > 0 ? NDV : 1]
do for [_i = 1:NDV] { DV[_i] = _u[_i] }
