#!/usr/bin/env bash
# budget.sh — jam_budget and `make budget` (pipeline/budget.mk) end to end
# on synthetic study scenes (realizations.tsv, events.jsonl and stamps of
# the eight scenes make budget names, written here; the cost scenes share
# their per-realization scatter, as shared seeds do) and the published
# results/paper_first3 verify and cost tables: every headline's rows, a
# paired and an unpaired knob effect against numbers computed here from the
# scenes' realizations.tsv, the realizations row (K, cpu_h, k_needed) from
# the cost table, the curves' ways, same bytes twice, bad input (exit 3,
# nothing written; a bad spec exit 2), figures/budget.gp, and make budget
# (a second run does nothing; without the scenes it fails saying to run
# make cost protocol).  Set KEEP=DIR to keep the data.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
repo=$(cd "$here/../.." && pwd)
case $BUILD in /*) ;; *) BUILD=$repo/$BUILD ;; esac
scratch budget
W=${KEEP:-$root/w}
mkdir -p "$W"
T=$BUILD/bin/jam_budget
[ -x "$T" ] || { echo "FAIL - $T not built"; exit 1; }
V=$repo/results/paper_first3/verify.tsv C=$repo/results/paper_first3/cost.tsv

# scene NAME N "MU..." "P..." NREAL ZSHIFT NMSHIFT CPU [NOCONV_R]
scene() {
    local d=$W/$1
    mkdir -p "$d"
    awk -v d="$d" -v n="$2" -v mus="$3" -v ps="$4" -v nr="$5" -v zs="$6" -v ns="$7" -v cpu="$8" \
        -v nc="${9:--1}" -v name="$1" '
    function nz(x) { return sin(12.9898 * x + 78.233) }
    BEGIN {
        OFS = "\t"; nm = split(mus, M, " "); np = split(ps, P, " "); h = 0
        for (k = 1; k <= length(name); k++) h += k * index("abcdefghijklmnopqrstuvwxyz0123456789_", substr(name, k, 1))
        print "# code_version: src-synthetic" > (d "/realizations.tsv")
        print "mu", "p_target", "realization", "converged", "z", "n_m", "phi_pR" > (d "/realizations.tsv")
        for (i = 1; i <= nm; i++) for (j = 1; j <= np; j++) {
            mu = M[i]; p = P[j]; pd = d "/points/mu_" mu "/p_" p
            system("mkdir -p " pd)
            printf "n = %d\nomega0 = 0.06\ndamp_initial = 0.1\ndamp_final = 0.1\nmu = %s\np_target = %s\n", n, mu, p > (pd "/stamp.txt")
            close(pd "/stamp.txt")
            for (r = 0; r < nr; r++) {
                base = 0.02 * nz(r + 10 * i + 100 * j); own = 0.004 * nz(h + 7 * r + i + j)
                z = 4.15 - 0.35 * (mu > 0.01) + base + own + zs
                m = 0.92 - 0.42 * (mu > 0.01) + 0.5 * base - own + ns
                printf "%s\t%s\t%d\t%d\t%.6f\t%.6f\t%.6f\n", mu, p, r, r != nc, z, m, 0.84 + base / 50 > (d "/realizations.tsv")
                printf "{\"event\":\"finish\",\"tool\":\"jam_simulate\",\"mu\":%s,\"p\":%s,\"realization\":%d,\"steps\":1000,\"wall_s\":2,\"cpu_s\":%.3f}\n", mu, p, r, cpu * (1 + 0.1 * nz(r)) > (d "/events.jsonl")
            }
        }
    }'
}
CP="0.001 0.1" PP="0.01 0.1"
scene cost_default 500 "$CP" "2e-5" 8 0 0 10 3
scene cost_dt01 500 "$CP" "2e-5" 8 -0.004 0.01 20
scene cost_dt04 500 "$CP" "2e-5" 8 0.01 -0.02 5
scene cost_tight 500 "$CP" "2e-5" 8 0 -0.003 15
scene cost_loose 500 "$CP" "2e-5" 8 0.002 0.03 6
scene protocol_n1000 1000 "$PP" "2e-5 5e-6" 8 -0.01 0.01 40
scene protocol_n500 500 "$PP" "2e-5 5e-6" 8 0 0 18
scene protocol_n250 250 "$PP" "2e-5 5e-6" 8 0.02 -0.02 8
KNOBS=(dt:default:$W/cost_default:$W/cost_dt01 dt:0.04:$W/cost_dt04:$W/cost_dt01
       stopping:default:$W/cost_default:$W/cost_tight stopping:loose:$W/cost_loose:$W/cost_tight
       N:500:$W/protocol_n500:$W/protocol_n1000:unpaired N:250:$W/protocol_n250:$W/protocol_n1000:unpaired)
mkdir -p "$W/a" "$W/b"
"$T" -o "$W/a/budget.tsv" --curves "$W/a/curves.tsv" --verify "$V" --scene-cost "$C" "${KNOBS[@]}" 2> "$root/err"
check "jam_budget on the synthetic scenes (exit $?)" '[ -s "$W/a/budget.tsv" ] && [ -s "$W/a/curves.tsv" ]' || cat "$root/err"
"$T" -o "$W/b/budget.tsv" --curves "$W/b/curves.tsv" --verify "$V" --scene-cost "$C" "${KNOBS[@]}" 2> /dev/null
check "same inputs, same bytes" 'cmp -s "$W/a/budget.tsv" "$W/b/budget.tsv" && cmp -s "$W/a/curves.tsv" "$W/b/curves.tsv"'

B=$W/a/budget.tsv
cols=$(awk '/^#/ { next } { print; exit }' "$B")
want="headline knob setting reference t measured mu p_target n_pairs effect effect_se resolved bound below_bar cpu_s cpu_ratio cpu_h k_needed k_needed_third"
check "budget.tsv columns" '[ "$cols" = "$(tr " " "\t" <<< "$want")" ]'
check "every column documented" '[ "$(grep -c "^# col " "$B")" -eq 19 ]'
nh=$(awk -F'\t' '!/^#/ && n++ { print $1 }' "$V" | wc -l)
check "9 rows per headline of verify.tsv ($nh headlines)" '[ "$(awk "!/^#/" "$B" | tail -n +2 | wc -l)" -eq $((9 * nh)) ]'

# get COL HEADLINE KNOB SETTING: one value by header name
get() {
    awk -F'\t' -v c="$1" -v h="$2" -v k="$3" -v s="$4" '/^#/ { next } !hd { for (i = 1; i <= NF; i++) x[$i] = i; hd = 1; next }
        $1 == h && $2 == k && $3 == s { print $x[c]; n++ } END { if (n != 1) print "rows=" n }' "$B"
}
near() { awk -v g="$1" -v w="$2" -v t="${3:-1e-8}" 'BEGIN { d = g - w; exit !(g != "" && g !~ /rows/ && (d < 0 ? -d : d) <= t) }'; }
# paired DIR REF MU P COL_EXPR: "mean se n" of the per-realization differences, converged in both
diffs() {
    awk -F'\t' -v mu="$3" -v p="$4" -v q="$5" -v unp="${6:-0}" '
        /^#/ { next } !(FILENAME in h) { h[FILENAME] = 1; for (i = 1; i <= NF; i++) k[$i] = i; f++; next }
        $k["mu"] + 0 != mu + 0 || $k["p_target"] + 0 != p + 0 || !$k["converged"] { next }
        { v = q == "d" ? $k["z"] - 3 - $k["n_m"] : $k[q]; if (f == 1) a[$k["realization"]] = v; else b[$k["realization"]] = v }
        function ms(arr, out,   i, n, s, m, qq) { n = 0; s = 0; for (i in arr) { n++; s += arr[i] } m = s / n
            for (i in arr) qq += (arr[i] - m) ^ 2; out["m"] = m; out["se"] = sqrt(qq / (n - 1) / n); out["n"] = n }
        END { if (unp) { ms(a, A); ms(b, R); printf "%.12g %.12g 0\n", A["m"] - R["m"], sqrt(A["se"] ^ 2 + R["se"] ^ 2); exit }
              for (i in a) if (i in b) d[i] = a[i] - b[i]; ms(d, D); printf "%.12g %.12g %d\n", D["m"], D["se"], D["n"] }' \
        "$W/$1/realizations.tsv" "$W/$2/realizations.tsv"
}
read -r m se n < <(diffs cost_default cost_dt01 0.001 2e-5 z)
g=$(get effect z00 dt default) gs=$(get effect_se z00 dt default) gn=$(get n_pairs z00 dt default)
check "z00, dt default: paired $g +- $gs over $gn pairs at mu 0.001 (here: $m +- $se, $n)" \
    'near "$g" "$m" && near "$gs" "$se" && [ "$gn" = "$n" ] && [ "$n" = 7 ]'
read -r m se n < <(diffs protocol_n250 protocol_n1000 0.1 5e-6 d 1)
g=$(get effect marginal_line N 250) gs=$(get effect_se marginal_line N 250)
check "marginal_line, N 250: unpaired $g +- $gs at mu 0.1, p 5e-6 (here: $m +- $se)" \
    'near "$g" "$m" && near "$gs" "$se" && [ "$(get mu marginal_line N 250)" = 0.1 ] && [ "$(get p_target marginal_line N 250)" = 5e-06 ]'
read -r m se n < <(diffs protocol_n500 protocol_n1000 0.01 5e-6 n_m 1)
check "n_m_small_mu, N 500 at the smallest mu 0.01 (here: $m)" 'near "$(get effect n_m_small_mu N 500)" "$m"'
check "an unmeasured headline (zinf): measured 0, effect nan" \
    '[ "$(get measured zinf dt default)" = 0 ] && [ "$(get effect zinf dt default)" = nan ]'
# the realizations row from verify.tsv and cost.tsv (K = 3, cpu_done_s 4304.56)
e=$(awk -F'\t' '$1 == "z00" { print $6 }' "$V") t=$(awk -F'\t' '$1 == "z00" { print $3 }' "$V")
kn=$(awk -v e="$e" -v t="$t" 'BEGIN { x = 3 * (3 * e / t) ^ 2; print (x == int(x) ? x : int(x) + 1) }')
check "z00 realizations 3: effect_se = e, cpu_h = 4304.56/3600, k_needed_third = $kn" \
    'near "$(get effect_se z00 realizations 3)" "$e" && near "$(get cpu_h z00 realizations 3)" "$(awk "BEGIN { printf \"%.10g\", 4304.56 / 3600 }")" 1e-9 && [ "$(get k_needed_third z00 realizations 3)" = "$kn" ]'
allx=$(awk -F'\t' '$1 == "z00" { print $11 - $5 }' "$V")
check "z00 fit_range all: all_x - x" 'near "$(get effect z00 fit_range all)" "$allx" && [ "$(get effect_se z00 fit_range all)" = nan ]'
ways=$(awk -F'\t' '/^#/ || $1 != "z00" { next } !($2 in s) { s[$2]; printf "%s|", $2 }' "$W/a/curves.tsv")
check "curves: the ways ($ways)" '[ "$ways" = "realizations|dt cost_dt01|stopping cost_tight|dt 0.04|stopping loose|N 500|N 250|" ]'
check "curves: 30 rows per way and headline" '[ "$(awk -F"\t" "!/^#/ && NF > 1" "$W/a/curves.tsv" | tail -n +2 | wc -l)" -eq $((2 * 7 * 30)) ]'

# bad input: nothing written
awk -F'\t' -v OFS='\t' '!/^#/ && $1 == "0.001" { $5 = 2 } { print }' "$C" > "$root/partial.tsv"
"$T" -o "$root/x.tsv" --curves "$root/xc.tsv" --verify "$V" --scene-cost "$root/partial.tsv" "${KNOBS[@]}" 2> "$root/err"
rc=$?
check "a cost table of unequal done: exit 3, named, nothing written" \
    '[ $rc -eq 3 ] && grep -q partial.tsv "$root/err" && [ ! -e "$root/x.tsv" ] && [ ! -e "$root/xc.tsv" ]'
"$T" -o "$root/x.tsv" --curves "$root/xc.tsv" --verify "$V" --scene-cost "$C" "${KNOBS[@]}" dt:0.01:$W/nowhere:$W/cost_dt01 2> "$root/err"
rc=$?
check "a missing scene folder: exit 3, named, nothing written" \
    '[ $rc -eq 3 ] && grep -q nowhere "$root/err" && [ ! -e "$root/x.tsv" ] && [ ! -e "$root/xc.tsv" ]'
"$T" -o "$root/x.tsv" --verify "$V" --scene-cost "$C" dt:0.01:$W/cost_dt01 2> /dev/null
rc=$?
check "a malformed knob spec: exit 2" '[ $rc -eq 2 ] && [ ! -e "$root/x.tsv" ]'

# the figure
gnuplot -c "$repo/figures/budget.gp" "$W/a/budget" "$W/a/curves.tsv" 2> "$root/gp.err"
check "figures/budget.gp makes budget.png and budget.pdf" '[ -s "$W/a/budget.png" ] && [ -s "$W/a/budget.pdf" ] && [ ! -s "$root/gp.err" ]' || cat "$root/gp.err"

# make budget on the scenes; a second run does nothing; without them it says what to run
mk -C "$repo" DATA="$W" budget > "$root/m1.log" 2>&1
check "make budget (exit $?)" '[ -s "$W/budget/budget.png" ] && cmp -s <(grep -v "^# \(verify\|scene_cost\|knob\|  against\|code_version\)" "$W/budget/budget.tsv") <(grep -v "^# \(verify\|scene_cost\|knob\|  against\|code_version\)" "$B")' || cat "$root/m1.log"
mk -C "$repo" DATA="$W" budget > "$root/m2.log" 2>&1
check "a second make budget does nothing" '[ ! -s "$root/m2.log" ]' || cat "$root/m2.log"
mkdir -p "$root/empty"
mk -C "$repo" DATA="$root/empty" budget > "$root/m3.log" 2>&1
rc=$?
check "make budget without the scenes: fails, says to run make cost protocol" \
    '[ $rc -ne 0 ] && grep -q "run make cost protocol first" "$root/m3.log" && [ ! -e "$root/empty/budget/budget.tsv" ]'
finish budget
