#!/usr/bin/env bash
# protocol.sh — `make protocol` (pipeline/protocol.mk) end to end on small
# copies of the study scenes (each protocol_*.scene with n, mu, p,
# realizations and the stopping rule of a test appended: the scene's own
# protocol keys stay), one variant per series: the sub-makes, the tables,
# the figures, and a second run doing nothing.  Checked against numbers
# computed here from the scenes' realizations.tsv: a rate variant's paired difference is the mean (and
# standard error) of its realization-by-realization differences from
# protocol_default, not from another scene; the reference's own difference
# is 0; the size table's differences are differences of means; size_zero.tsv
# carries each scene's zero.tsv (jam_extrapolate).  Then protocol-plan's
# total, same bytes from the table tool twice, and a missing input (exit 3,
# nothing written).  Set KEEP=DIR to keep the data.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
. "$here/lib/check.sh"
workdir protocol
W=${KEEP:-$tmp/w}
S=$tmp/scenes
mkdir -p "$W" "$S"
T=$BUILD/bin/jam_protocol_table
[ -x "$T" ] || { echo "FAIL $T not built"; exit 1; }

# small copies: N/10 (keeps the size series' order), one mu, the tiny
# scene's stopping rule; one pressure for the rate and drag scenes, three for
# the size scenes (their p -> 0 fits)
for f in "$root"/pipeline/scenes/protocol_*.scene; do
    n=$(sed -n 's/^n = //p' "$f")
    case $f in *protocol_n*) ps="1e-3 3e-4 1e-4" ;; *) ps="1e-4" ;; esac
    # (the keys set here taken out first: a scene gives each key once)
    { grep -vE '^(n|mu_list|p_list|realizations|hold_steps|tol_force) *=' "$f"
      echo "n = $((n / 10))"; echo "mu_list = 0.1"; echo "p_list = $ps"
      echo "realizations = 2"; echo "hold_steps = 500"; echo "tol_force = 1e-4"; } > "$S/$(basename "$f")"
done
mk() { make --no-print-directory -C "$root" BUILD="$BUILD" DATA="$W" PROTOCOL_SCENE_DIR="$S" \
          PROTOCOL_RATE="protocol_rate0p006 protocol_default" PROTOCOL_DRAG="protocol_default protocol_drag0p3" \
          PROTOCOL_SIZE="protocol_n250 protocol_n500" "$@"; }
start=$(date +%s)
mk -j2 protocol > "$tmp/a.log" 2>&1
rc=$?
[ $rc -eq 0 ] && ok "make protocol on the small scenes ($(($(date +%s) - start)) s)" || { bad "make protocol: exit $rc"; tail -30 "$tmp/a.log"; }
grep -q "jobserver unavailable" "$tmp/a.log" && bad "a sub-make lost the jobserver" || ok "the sub-makes share make's job slots"
mk -j2 protocol > "$tmp/b.log" 2>&1
grep -qE "simulate|protocol_table|gnuplot|extrapolate" "$tmp/b.log" && { bad "a second make protocol reran steps"; cat "$tmp/b.log"; } ||
    ok "a second make protocol does nothing"
P=$W/protocol
for f in rate.tsv drag.tsv size.tsv size_zero.tsv rate_trend.tsv drag_trend.tsv protocol.pdf protocol.png protocol_size.pdf protocol_size.png; do
    [ -s "$P/$f" ] && ok "$f made" || bad "$f missing"
done
cols=$(awk '/^#/ { next } { print; exit }' "$P/rate.tsv" 2>/dev/null)
rules="e1e-8 e1e-6 e1e-4 e1e-2 e3e-2 jump"
want="N inv_N omega0 damp_initial damp_final mu p_target n_real n_dropped d d_se z z_se n_m n_m_se phi_pR phi_pR_se"
for r in $rules; do want="$want d_$r d_${r}_se"; done
want="$want n_pairs dd dd_se dz dz_se dn_m dn_m_se dphi_pR dphi_pR_se"
for r in $rules; do want="$want dd_$r dd_${r}_se"; done
want="$want n_real_needed cpu_s"
[ "$cols" = "$(tr ' ' '\t' <<< "$want")" ] && ok "rate.tsv has the study's columns" || bad "rate.tsv columns: $cols"

# get FILE COL [FILTER_COL VALUE]...: the value of COL in the one row that matches
get() {
    local f=$1 c=$2; shift 2
    awk -F'\t' -v c="$c" -v filt="$*" '
        /^#/ { next } !h { for (i = 1; i <= NF; i++) k[$i] = i; h = 1; nf = split(filt, F, " "); next }
        { m = 1; for (i = 1; i < nf; i += 2) if ($k[F[i]] + 0 != F[i + 1] + 0) m = 0 }
        m { print $k[c]; n++ } END { if (n != 1) print "rows=" n }' "$f"
}
near() { awk -v g="$1" -v w="$2" -v t="${3:-1e-8}" 'BEGIN { d = g - w; exit !(g != "" && g !~ /rows/ && (d < 0 ? -d : d) <= t) }'; }
# paired: d per realization of both scenes (converged in both), mean and s.e. of the differences
paired() {   # paired VARIANT REF P [NM]: "mean se npairs" of d = z - 3 - NM (default n_m)
    awk -F'\t' -v p="$3" -v nm="${4:-n_m}" '
        /^#/ { next } !(FILENAME in h) { h[FILENAME] = 1; for (i = 1; i <= NF; i++) k[$i] = i; f++; next }
        $k["p_target"] + 0 != p + 0 || !$k["converged"] { next }
        { d = $k["z"] - 3 - $k[nm]; if (f == 1) v[$k["realization"]] = d; else r[$k["realization"]] = d }
        END { for (i in v) if (i in r) { x[++n] = v[i] - r[i]; s += x[n] }
              m = s / n; for (i = 1; i <= n; i++) q += (x[i] - m) ^ 2
              printf "%.12g %.12g %d\n", m, (n > 1 ? sqrt(q / (n - 1) / n) : "nan"), n }' "$W/$1/realizations.tsv" "$W/$2/realizations.tsv"
}
read -r m se n < <(paired protocol_rate0p006 protocol_default 1e-4)
got=$(get "$P/rate.tsv" dd omega0 0.006 p_target 1e-4); gse=$(get "$P/rate.tsv" dd_se omega0 0.006 p_target 1e-4)
gn=$(get "$P/rate.tsv" n_pairs omega0 0.006 p_target 1e-4)
near "$got" "$m" && near "$gse" "$se" && [ "$gn" = "$n" ] &&
    ok "rate variant: paired dd = $got +- $gse over $gn pairs (computed here: $m +- $se)" ||
    bad "rate variant: dd $got +- $gse ($gn pairs), want $m +- $se ($n)"
# d under the other counting rules: the same pairing, z - 3 - n_m_<rule>
for r in e1e-2 jump; do
    read -r rm rse _ < <(paired protocol_rate0p006 protocol_default 1e-4 "n_m_$r")
    rgot=$(get "$P/rate.tsv" "dd_$r" omega0 0.006 p_target 1e-4); rgse=$(get "$P/rate.tsv" "dd_${r}_se" omega0 0.006 p_target 1e-4)
    near "$rgot" "$rm" && near "$rgse" "$rse" && ok "rate variant: paired dd_$r = $rgot +- $rgse (computed here: $rm +- $rse)" ||
        bad "rate variant: dd_$r $rgot +- $rgse, want $rm +- $rse"
done
# one rate variant, one decade below the reference: d per decade = -dd
gs=$(get "$P/rate_trend.tsv" d_slope p_target 1e-4)
want=$(awk -v d="$got" 'BEGIN { printf "%.12g", -d }')
near "$gs" "$want" && ok "rate_trend.tsv: d per decade of omega0 = $gs (one variant a decade down: -dd)" ||
    bad "rate_trend d_slope $gs, want $want"
read -r m2 _ _ < <(paired protocol_rate0p006 protocol_drag0p3 1e-4)
near "$m" "$m2" && bad "the test cannot tell the reference from the drag variant (same d)" ||
    ok "the paired difference is against protocol_default, not protocol_drag0p3 ($m vs $m2)"
read -r m se n < <(paired protocol_drag0p3 protocol_default 1e-4)
got=$(get "$P/drag.tsv" dd damp_final 0.3 p_target 1e-4)
near "$got" "$m" && ok "drag variant: paired dd = $got" || bad "drag variant: dd $got, want $m"
got=$(get "$P/rate.tsv" dd omega0 0.06 p_target 1e-4); gse=$(get "$P/rate.tsv" dd_se omega0 0.06 p_target 1e-4)
[ "$got" = 0 ] && [ "$gse" = 0 ] && ok "the reference's own difference is 0" || bad "reference dd = $got +- $gse"
# size: unpaired, difference of the means
meand() { awk -F'\t' -v p="$2" '/^#/ { next } !h { for (i = 1; i <= NF; i++) k[$i] = i; h = 1; next }
    $k["p_target"] + 0 == p + 0 && $k["converged"] { s += $k["z"] - 3 - $k["n_m"]; n++ } END { printf "%.12g\n", s / n }' "$W/$1/realizations.tsv"; }
want=$(awk -v a="$(meand protocol_n250 1e-4)" -v b="$(meand protocol_n500 1e-4)" 'BEGIN { printf "%.12g", a - b }')
got=$(get "$P/size.tsv" dd N 25 p_target 1e-4)
near "$got" "$want" && ok "size: dd = difference of the means ($got)" || bad "size: dd $got, want $want"
z0=$(awk -F'\t' '/^#/ { next } !h { for (i = 1; i <= NF; i++) k[$i] = i; h = 1; next } { print $k["dml0"] }' "$W/protocol_n250/zero.tsv")
got=$(get "$P/size_zero.tsv" d0 N 25)
near "$got" "$z0" && ok "size_zero.tsv: d0 = the scene's zero.tsv dml0 ($got)" || bad "size_zero d0 $got, want $z0"

# the cost from the study's own logs
mk protocol-plan > "$tmp/plan.log" 2>&1
grep -qE '^protocol study: CPU [0-9.]+ h' "$tmp/plan.log" && grep -q '^protocol_rate0p006 .*pairs)' "$tmp/plan.log" &&
    ok "protocol-plan: a total, the variant's cost ratio from its paired packings" || { bad "protocol-plan"; cat "$tmp/plan.log"; }

# same bytes twice; a missing input: exit 3, nothing written
"$T" -o "$P/again.tsv" "$W/protocol_default" "$W/protocol_rate0p006" 2> /dev/null
cmp -s "$P/again.tsv" "$P/rate.tsv" && ok "same inputs, same bytes" || bad "rate.tsv differs on a rerun"
"$T" -o "$tmp/x.tsv" --zero "$tmp/xz.tsv" "$W/protocol_default" "$W/nowhere" 2> "$tmp/err"
rc=$?
[ $rc -eq 3 ] && grep -q "nowhere" "$tmp/err" && [ ! -e "$tmp/x.tsv" ] && [ ! -e "$tmp/xz.tsv" ] &&
    ok "a missing scene folder: exit 3, named, nothing written" || { bad "missing input: exit $rc"; cat "$tmp/err"; }

finish protocol.sh
