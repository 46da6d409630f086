#!/usr/bin/env bash
# branches.sh — the drag-off branches study (pipeline/branches.mk).  First
# the rule of pipeline/branch_summary.sh on synthetic rows whose answer is
# worked out here: two clear clusters of rs_final are two branches, with
# each branch's means and standard errors; an even spread is one branch;
# a lone packing far from the rest is a branch of its own (the other
# group's s.d. is the scale); two packings are too few to tell; GAP_RATIO
# moves the verdict where the table's gap_ratio says it would.  Then `make
# branches` end to end on the tiny scene: one row per packing whose
# rs_final is the packing's own parameter and whose statistics are its
# rNN.stats.tsv's, and one summary row per point; the event log's columns
# from a synthetic log (a rerun, a resumed run) and a missing log refused.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
. "$here/lib/check.sh"
workdir branches
col() {   # col TABLE MU P NAME: the value of column NAME in the row of (MU, P)
    awk -F'\t' -v mu="$2" -v p="$3" -v name="$4" '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
        $1 + 0 == mu + 0 && $2 + 0 == p + 0 { print $c[name] }' "$1"; }

# ---- the rule, on synthetic rows ---------------------------------------------------
# point (1, 5e-6): rs 0.975..0.978 (s.d. 0.00129) and 0.996..0.998 (s.d. 0.001):
#   gap 0.018, gap_ratio 0.018 / 0.00129 = 13.9 -> two branches, 3 high;
#   high z = (3.10 + 3.12 + 3.14) / 3 = 3.12, s.e. 0.02 / sqrt(3) = 0.0115;
#   z_all fell with the drag off by 0.02 0.04 (one untraced) 0.06 in the low
#   branch (mean 0.04) and 0.3 0.4 0.5 in the high one (mean 0.4): 6 traced
# point (1, 5e-5): rs evenly spaced 0.980..0.984: gap 0.001, one branch
# point (10, 5e-6): 0.970 | 0.990 0.991: a lone low packing, gap 0.02 over the
#   high pair's s.d. 0.000707 = 28.3 -> two branches, 2 high
# point (100, 5e-6): two packings -> one branch, no gap_ratio
{ printf '# code_version: src-test\n'
  printf 'mu\tp_target\trealization\tz\tphi_pR\tphi_mR\trattler_fraction\trs_final\tz_all_drag_on\tz_all_min_drag_off\tcheckpoints_drag_off\tpath\n'
  printf '1\t5e-06\t%d\t%s\t0.76\t0.70\t0.1\t%s\t2.8\t%s\t3\tx\n' 0 3.00 0.975 2.78 1 3.02 0.976 2.76 2 3.04 0.977 nan \
      3 3.06 0.978 2.74 4 3.10 0.996 2.5 5 3.12 0.997 2.4 6 3.14 0.998 2.3
  printf '1\t5e-05\t%d\t3.2\t0.77\t0.70\t0.08\t%s\tnan\tnan\t0\tx\n' 0 0.980 1 0.981 2 0.982 3 0.983 4 0.984
  printf '10\t5e-06\t%d\t3.1\t0.78\t0.70\t0.1\t%s\tnan\tnan\t0\tx\n' 0 0.990 1 0.970 2 0.991
  printf '100\t5e-06\t%d\t3.1\t0.78\t0.70\t0.1\t%s\tnan\tnan\t0\tx\n' 0 0.970 1 0.990
} > "$tmp/rows.tsv"
if "$root/pipeline/branch_summary.sh" "$tmp/rows.tsv" > "$tmp/b.tsv" 2> "$tmp/err"; then
    T=$tmp/b.tsv
    [ "$(col $T 1 5e-6 branches) $(col $T 1 5e-6 n_high) $(col $T 1 5e-6 gap)" = "2 3 0.018" ] \
        && ok "two clusters of rs_final: two branches, 3 packings high, the gap between them" \
        || bad "two clusters: $(grep -v '^#' $T | head -2)"
    awk -v g="$(col $T 1 5e-6 gap_ratio)" 'BEGIN { exit !(g > 13.8 && g < 14.0) }' \
        && ok "gap_ratio: the gap over the larger group's s.d. (13.9)" || bad "gap_ratio $(col $T 1 5e-6 gap_ratio)"
    [ "$(col $T 1 5e-6 z_high) $(col $T 1 5e-6 z_high_se) $(col $T 1 5e-6 z_low)" = "3.12 0.0115 3.03" ] \
        && ok "each branch's mean z and its s.e. over its own packings" \
        || bad "branch means: $(col $T 1 5e-6 z_high) $(col $T 1 5e-6 z_high_se) $(col $T 1 5e-6 z_low)"
    [ "$(col $T 1 5e-6 n_traced) $(col $T 1 5e-6 dz_off_low) $(col $T 1 5e-6 dz_off_high) $(col $T 1 5e-5 dz_off_low)" = "6 0.04 0.4 nan" ] \
        && ok "dz_off: each branch's mean fall of z_all with the drag off, over its traced packings only" \
        || bad "dz_off: $(col $T 1 5e-6 n_traced) $(col $T 1 5e-6 dz_off_low) $(col $T 1 5e-6 dz_off_high) $(col $T 1 5e-5 dz_off_low)"
    [ "$(col $T 1 5e-5 branches) $(col $T 1 5e-5 n_high) $(col $T 1 5e-5 z_high) $(col $T 1 5e-5 n)" = "1 0 nan 5" ] \
        && ok "an even spread: one branch, the high columns nan" || bad "even spread: $(grep -v '^#' $T | sed -n 3p)"
    [ "$(col $T 10 5e-6 branches) $(col $T 10 5e-6 n_high) $(col $T 10 5e-6 gap_ratio)" = "2 2 28.3" ] \
        && ok "a lone packing far from the rest: a branch, scaled by the other group's s.d. (28.3)" \
        || bad "lone packing: $(grep -v '^#' $T | sed -n 4p)"
    [ "$(col $T 100 5e-6 branches) $(col $T 100 5e-6 gap_ratio)" = "1 nan" ] \
        && ok "two packings: one branch, no gap_ratio" || bad "two packings: $(grep -v '^#' $T | sed -n 5p)"
    grep -q '^# code_version: src-test$' $T && ok "the rows' code version is carried" || bad "no code_version line"
else
    bad "branch_summary.sh: $(cat "$tmp/err")"
fi
GAP_RATIO=20 "$root/pipeline/branch_summary.sh" "$tmp/rows.tsv" > "$tmp/b20.tsv"
[ "$(col $tmp/b20.tsv 1 5e-6 branches)" = 1 ] && ok "GAP_RATIO=20 > 13.9: the same point is one branch" \
    || bad "GAP_RATIO=20: $(col $tmp/b20.tsv 1 5e-6 branches)"
# a table longer than a pipe's buffer (the paper grid's is 2340 rows): every point kept
awk 'BEGIN { printf "mu\tp_target\trealization\tz\tphi_pR\tphi_mR\trattler_fraction\trs_final\tz_all_drag_on\tz_all_min_drag_off\tpath\n"
             for (m = 1; m <= 40; m++) for (r = 0; r < 100; r++) printf "%d\t5e-06\t%d\t3\t0.8\t0.7\t0.1\t%.4f\tnan\tnan\tx\n", m, r, 1 + r / 1e4 }' \
    > "$tmp/long.tsv"
[ "$("$root/pipeline/branch_summary.sh" "$tmp/long.tsv" | grep -vc '^#')" = 41 ] \
    && ok "4000 rows: all 40 points summarised" || bad "4000 rows: $("$root/pipeline/branch_summary.sh" "$tmp/long.tsv" 2>&1 | tail -2)"
sed 's/rs_final/rs/' "$tmp/rows.tsv" > "$tmp/bad.tsv"
out=$("$root/pipeline/branch_summary.sh" "$tmp/bad.tsv" 2>&1); rc=$?
[ $rc = 3 ] && echo "$out" | grep -q "no column rs_final" && ok "a missing column -> exit 3, named" \
    || bad "missing column: exit $rc: $out"

# ---- make branches on the tiny scene -----------------------------------------------
W=$tmp/w
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -C "$root" BUILD="$BUILD" DATA="$W" LEDGER_DIR= "$@"; }
if mk -j2 SCENE=tiny branches > "$tmp/run.log" 2>&1; then
    ok "make SCENE=tiny branches"
    R=$W/tiny/branches/rows.tsv
    n=$(grep -vc '^#' "$R"); np=$(ls "$W"/tiny/points/*/*/r*.h5 | grep -vc stats)
    [ $((n - 1)) = "$np" ] && ok "rows.tsv: one row per packing ($np)" || bad "rows.tsv: $((n - 1)) rows, $np packings"
    same=0 diff=0
    while IFS=$'\t' read -r mu p r z phi phim rat rs z1 z3 n3 path; do
        want_rs=$("$BUILD/bin/jam_packing_content" --meta rs_final "$W/tiny/$path")
        want_z=$(awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next } { print $c["z"] }' \
                 "$W/tiny/${path%.h5}.stats.tsv")
        if [ "$rs" = "$want_rs" ] && [ "$z" = "$want_z" ]; then same=$((same + 1)); else diff=$((diff + 1)); fi
    done < <(grep -v '^#' "$R" | tail -n +2)
    [ $diff = 0 ] && [ $same = "$np" ] && ok "each row's rs_final is its packing's, its z its rNN.stats.tsv's" \
        || bad "rows: $diff differ"
    # the event log's part: the latest fresh run of a packing counts, a resumed one continues it
    rel=$(grep -v '^#' "$R" | sed -n 2p | cut -f12)
    ev() { printf '{"event":"%s","tool":"jam_simulate","target":"/somewhere/tiny/%s"%s}\n' "$1" "$rel" "$2"; }
    { ev start ',"scene":"tiny","resumed_at_step":-1'; ev checkpoint ',"step":1,"z_all":2.9,"stage":1'
      ev checkpoint ',"step":2,"z_all":2.5,"stage":3'
      ev start ',"scene":"tiny","resumed_at_step":-1'; ev checkpoint ',"step":1,"z_all":3.0,"stage":1'
      ev checkpoint ',"step":2,"z_all":2.8,"stage":3'; ev start ',"scene":"tiny","resumed_at_step":2'
      ev checkpoint ',"step":3,"z_all":2.6,"stage":3'; ev checkpoint ',"step":4,"z_all":2.7,"stage":3'
      ev finish ',"steps":4'; } > "$tmp/events.jsonl"
    got=$("$root/pipeline/branch_rows.sh" "$BUILD/bin/jam_packing_content" "$W/tiny" "$tmp/events.jsonl" "$rel" \
          | grep -v '^#' | tail -n 1 | cut -f9-11)
    [ "$got" = "$(printf '3.0\t2.6\t3')" ] \
        && ok "events: the latest fresh run's last drag-on z_all, its lowest drag-off one over the resumed part too, 3 checkpoints" \
        || bad "events: $got"
    out=$("$root/pipeline/branch_rows.sh" "$BUILD/bin/jam_packing_content" "$W/tiny" "$tmp/none.jsonl" "$rel" 2>&1); rc=$?
    [ $rc = 3 ] && echo "$out" | grep -q "none.jsonl: cannot read" && ok "a missing event log -> exit 3, named" \
        || bad "missing log: exit $rc: $out"
    # @LIST (pipeline/path_list.sh): the paths from a file, white space apart,
    # the same rows as from the command line; a list that is not there named
    paths=$(grep -v '^#' "$R" | tail -n +2 | cut -f12)
    printf '%s  \n' $paths > "$tmp/paths.list"
    cmp -s <("$root/pipeline/branch_rows.sh" "$BUILD/bin/jam_packing_content" "$W/tiny" - @"$tmp/paths.list") \
           <("$root/pipeline/branch_rows.sh" "$BUILD/bin/jam_packing_content" "$W/tiny" - $paths) \
        && ok "@LIST: the same rows as the paths on the command line" || bad "@LIST rows differ"
    out=$("$root/pipeline/branch_rows.sh" "$BUILD/bin/jam_packing_content" "$W/tiny" - @"$tmp/no.list" 2>&1); rc=$?
    [ $rc = 3 ] && echo "$out" | grep -q "no.list: cannot read (the @LIST of paths)" && ok "a missing @LIST -> exit 3, named" \
        || bad "missing @LIST: exit $rc: $out"
    npts=$(ls -d "$W"/tiny/points/*/* | wc -l)
    [ $(($(grep -vc '^#' "$W/tiny/branches/branches.tsv") - 1)) = "$npts" ] \
        && ok "branches.tsv: one row per point ($npts)" || bad "branches.tsv rows"
else
    bad "make SCENE=tiny branches"; tail -20 "$tmp/run.log"
fi
finish branches.sh
