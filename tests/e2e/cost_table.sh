#!/usr/bin/env bash
# cost_table.sh — jam_study_table cost and jam_study_table damping (the
# tables of make cost / make damping, pipeline/cost.mk) on a tiny synthetic
# build tree (two scenes, one of them a reference): means and
# standard errors over converged realizations only, paired deviations, CPU
# from the last jam_simulate finish event of each packing (not run_step.sh's
# own line, not an earlier run), parameters from the point stamps, the
# fraction at the cap and the marginal-line distance, same bytes twice and
# the bytes of the awk scripts it replaced (tests/e2e/expected/), and the
# error paths (usage 2, bad input 3, no partial output).  Then
# figures/cost.gp and figures/damping.gp on the tables.  Set KEEP=DIR to keep.
set -u
BUILD=${BUILD:-build}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/lib/check.sh"
workdir cost_table
out=${KEEP:-$tmp/out}
mkdir -p "$out"
ST=$root/$BUILD/bin/jam_study_table
[ -x "$ST" ] || { echo "cost_table.sh: $ST missing (make BUILD=$BUILD tools)"; exit 1; }
CT() { "$ST" cost "$@"; }
DT() { "$ST" damping "$@"; }

# scene NAME TOL_FORCE DT_FRACTION DAMP_FINAL: writes the points' stamps
stamp() {   # stamp DIR MU P TOL_FORCE DT DAMP_FINAL
    mkdir -p "$1"
    printf '%s\n' "n = 500" "damp_initial = 0.01" "damp_final = $6" "damp_switch_ke = 0.10000000000000001" \
        "dt_fraction = $5" "tol_force = $4" "tol_ke = 1e-10" "hold_steps = 10000" \
        "mu = $2" "p_target = $3" > "$1/stamp.txt"
}
hdr=$(printf '%s\t' mu p_target realization converged N N_i N_c N_rattlers z n_m rattler_fraction \
      phi_pR phi_mR pressure mean_fn N_m_1e-8 N_m_1e-6 N_m_1e-4)
hdr=${hdr%$'\t'}
B=$tmp/build
# level scene "lvl": mu 0.1 (4 packings, r3 not converged) and mu 0.001 (2 packings)
mkdir -p "$B/lvl" "$B/ref"
stamp "$B/lvl/points/mu_0.1/p_2e-5" 0.10000000000000001 2.0000000000000002e-05 1.0000000000000001e-05 0.02 0.050000000000000003
stamp "$B/lvl/points/mu_0.001/p_2e-5" 0.001 2.0000000000000002e-05 1.0000000000000001e-05 0.02 0.050000000000000003
stamp "$B/ref/points/mu_0.1/p_2e-5" 0.10000000000000001 2.0000000000000002e-05 9.9999999999999995e-08 0.01 0.01
stamp "$B/ref/points/mu_0.001/p_2e-5" 0.001 2.0000000000000002e-05 9.9999999999999995e-08 0.01 0.01
{ echo "# tool: jam_tsvcat"; echo "# code_version: src-aaaa"; echo "# col mu: 1, friction"; echo "$hdr"
  # mu p r conv N N_i N_c N_r z n_m rat phi_pR phi_mR p fn Nm8 Nm6 Nm4
  printf '0.001\t2e-05\t0\t1\t500\t480\t1000\t20\t4.1\t1.0\t0.04\t0.84\t0.81\t2e-05\t1e-5\t480\t500\t505\n'
  printf '0.001\t2e-05\t1\t1\t500\t480\t1000\t20\t4.3\t0.8\t0.04\t0.83\t0.81\t2e-05\t1e-5\t380\t400\t405\n'
  printf '0.1\t2e-05\t0\t1\t500\t476\t900\t24\t3.8\t0.5\t0.048\t0.822\t0.79\t2e-05\t2e-5\t240\t250\t260\n'
  printf '0.1\t2e-05\t1\t1\t500\t476\t900\t24\t3.9\t0.4\t0.050\t0.824\t0.79\t2e-05\t2e-5\t180\t200\t210\n'
  printf '0.1\t2e-05\t2\t1\t500\t476\t900\t24\t4.0\t0.0\t0.052\t0.826\t0.79\t2e-05\t2e-5\t0\t9\t20\n'
  printf '0.1\t2e-05\t3\t0\t500\t476\t900\t24\t9.9\t9.9\t0.9\t0.99\t0.99\t2e-05\t2e-5\t0\t0\t0\n'
} > "$B/lvl/realizations.tsv"
{ echo "# code_version: src-bbbb"; echo "$hdr"
  printf '0.001\t2e-05\t0\t1\t500\t480\t1000\t20\t4.0\t1.1\t0.04\t0.85\t0.81\t2e-05\t1e-5\t500\t500\t505\n'
  printf '0.001\t2e-05\t1\t1\t500\t480\t1000\t20\t4.2\t0.9\t0.04\t0.84\t0.81\t2e-05\t1e-5\t380\t400\t405\n'
  printf '0.1\t2e-05\t0\t1\t500\t476\t900\t24\t3.7\t0.45\t0.048\t0.821\t0.79\t2e-05\t2e-5\t240\t250\t260\n'
  printf '0.1\t2e-05\t1\t1\t500\t476\t900\t24\t3.85\t0.35\t0.050\t0.823\t0.79\t2e-05\t2e-5\t180\t200\t210\n'
  printf '0.1\t2e-05\t2\t0\t500\t476\t900\t24\t3.95\t0.1\t0.052\t0.827\t0.79\t2e-05\t2e-5\t0\t9\t20\n'
  printf '0.1\t2e-05\t3\t1\t500\t476\t900\t24\t3.5\t0.2\t0.052\t0.827\t0.79\t2e-05\t2e-5\t0\t9\t20\n'
} > "$B/ref/realizations.tsv"
ev() {   # ev SCENE MU P R STEPS CPU WALL: jam_simulate's finish line, then run_step.sh's
    printf '{"time":"t","event":"start","tool":"jam_simulate","target":"x/r%02d.h5","scene":"%s","mu":%s,"p":%s,"realization":%d,"n":500}\n' "$4" "$1" "$2" "$3" "$4"
    printf '{"time":"t","event":"finish","tool":"jam_simulate","target":"x/r%02d.h5","scene":"%s","mu":%s,"p":%s,"realization":%d,"n":500,"steps":%s,"wall_s":%s,"cpu_s":%s,"status":"ok","converged":1}\n' "$4" "$1" "$2" "$3" "$4" "$5" "$7" "$6"
    printf '{"time":"t","event":"finish","tool":"jam_simulate","target":"x/r%02d.h5","exit":0,"wall_s":99,"cpu_s":0.000}\n' "$4"
}
{ ev lvl 0.1 2e-05 0 999 999 999     # an earlier run of r00: the later one counts
  ev lvl 0.1 2e-05 0 100000 2.5 5.0; ev lvl 0.1 2e-05 1 200000 3.5 7.0
  ev lvl 0.1 2e-05 2 300000 4.5 9.0; ev lvl 0.1 2e-05 3 400000 5.5 11.0
  ev lvl 0.001 2e-05 0 500000 10 20; ev lvl 0.001 2e-05 1 700000 14 28
  printf '{"time":"t","event":"finish","tool":"jam_extract","target":"x/r00.stats.h5","exit":0,"wall_s":1,"cpu_s":1}\n'
} > "$B/lvl/events.jsonl"
{ for r in 0 1 2 3; do ev ref 0.1 2e-05 $r 1000000 20 40; done
  ev ref 0.001 2e-05 0 1000000 30 60; ev ref 0.001 2e-05 1 1000000 34 68; } > "$B/ref/events.jsonl"

# get FILE FILTER_COL FILTER_VAL FILTER2_COL FILTER2_VAL COL: one value by header name
get() {
    awk -F'\t' -v a="$2" -v av="$3" -v b="$4" -v bv="$5" -v c="$6" '
        /^#/ { next } !h { for (i = 1; i <= NF; i++) k[$i] = i; h = 1; next }
        $k[a] == av && $k[b] + 0 == bv + 0 { print $k[c]; n++ } END { if (n != 1) print "rows=" n }' "$1"
}
# near GOT WANT [TOL]: equal within TOL (absolute, default 1e-9)
near() { awk -v g="$1" -v w="$2" -v t="${3:-1e-9}" 'BEGIN { d = g - w; exit !(g != "" && (d < 0 ? -d : d) <= t) }'; }
check() {   # check LABEL FILE FCOL FVAL MU COL WANT
    local got; got=$(get "$2" "$3" "$4" mu "$5" "$6")
    if [ "$7" = nan ]; then [ "$got" = nan ] && ok "$1" || bad "$1: got '$got', want nan"
    elif near "$got" "$7"; then ok "$1"; else bad "$1: got '$got', want $7"; fi
}

# ---- cost ------------------------------------------------------------------
C=$out/cost.tsv
if CT -b "$B" -o "$C" tol:lvl:ref tol:ref:ref 2>"$tmp/err"; then ok "jam_study_table cost runs"
else bad "jam_study_table cost failed:"; cat "$tmp/err"; fi
nrows=$(grep -vc '^#' "$C" || true)
[ "$nrows" = 5 ] && ok "cost: header + 4 rows (2 levels x 2 points)" || bad "cost: $nrows lines, want 5"
# lvl, mu 0.1: converged r0..r2: z 3.8 3.9 4.0 -> 3.9 +- 0.1/sqrt(3); r3 (9.9) dropped
check "cost: n_real counts converged only" "$C" level lvl 0.1 n_real 3
check "cost: n_dropped" "$C" level lvl 0.1 n_dropped 1
check "cost: z mean without the unconverged packing" "$C" level lvl 0.1 z 3.9
check "cost: z s.e." "$C" level lvl 0.1 z_se 0.05773502692
check "cost: n_m mean" "$C" level lvl 0.1 n_m 0.3
check "cost: phi_pR mean" "$C" level lvl 0.1 phi_pR 0.824
# CPU over every packing (converged or not), last finish event per packing
check "cost: cpu_s mean, later run and all packings" "$C" level lvl 0.1 cpu_s 4.0
check "cost: cpu_s s.e." "$C" level lvl 0.1 cpu_s_se 0.6454972244
check "cost: wall_s mean" "$C" level lvl 0.1 wall_s 8.0
check "cost: steps mean" "$C" level lvl 0.1 steps 250000
# paired: r0 and r1 converged in both (r2 not in ref, r3 not in lvl)
check "cost: n_paired" "$C" level lvl 0.1 n_paired 2
check "cost: dz paired mean" "$C" level lvl 0.1 dz 0.075
check "cost: dz paired s.e." "$C" level lvl 0.1 dz_se 0.025
check "cost: dn_m paired" "$C" level lvl 0.1 dn_m 0.05
check "cost: dphi_pR paired" "$C" level lvl 0.1 dphi_pR 0.001
check "cost: mu 0.001 dz (two pairs)" "$C" level lvl 0.001 dz 0.1
check "cost: mu 0.001 dn_m (negative)" "$C" level lvl 0.001 dn_m -0.1
check "cost: mu 0.001 dn_m_se (equal differences)" "$C" level lvl 0.001 dn_m_se 0
check "cost: reference row deviates by 0" "$C" level ref 0.1 dz 0
check "cost: tol_force from the stamp" "$C" level ref 0.1 tol_force 1e-7
check "cost: dt_fraction from the stamp" "$C" level lvl 0.1 dt_fraction 0.02
check "cost: hold_steps from the stamp" "$C" level lvl 0.1 hold_steps 10000
[ "$(get "$C" level lvl mu 0.1 series)" = tol ] && ok "cost: series column" || bad "cost: series column"
order=$(awk -F'\t' '/^#/ { next } !h { h = 1; next } { printf "%s/%s ", $4, $2 }' "$C")
[ "$order" = "0.001/lvl 0.001/ref 0.1/lvl 0.1/ref " ] && ok "cost: rows by point (ascending mu), then level" \
    || bad "cost: row order '$order'"
grep -q '^# scene lvl: code_version: src-aaaa' "$C" && ok "cost: provenance line" || bad "cost: no provenance line for lvl"
CT -b "$B" -o "$out/c2.tsv" tol:lvl:ref tol:ref:ref && cmp -s "$C" "$out/c2.tsv" \
    && ok "cost: same bytes twice" || bad "cost: output differs between two runs"
grep -q "^# build: \.\./build/\.$" "$C" && ok "cost: the scenes' folder named relative to the table (no machine path)" \
    || bad "cost: build line $(grep "^# build:" "$C")"

# the bytes of the awk script this tool replaced (pipeline/cost_table.sh of
# 0fd2c4d) on this tree, but the tool line (and the build folder, a temporary)
norm() { sed 's|^# build: .*|# build: BUILD|' "$1"; }
cmp -s <(norm "$C") "$here/expected/cost_table.tsv" && ok "cost: the old cost_table.sh's bytes" \
    || { bad "cost: differs from tests/e2e/expected/cost_table.tsv:"; diff <(norm "$C") "$here/expected/cost_table.tsv" | head; }

# ---- damping ---------------------------------------------------------------
D=$out/damping.tsv
if DT -b "$B" -o "$D" ref lvl 2>"$tmp/err"; then ok "jam_study_table damping runs"
else bad "jam_study_table damping failed:"; cat "$tmp/err"; fi
# lvl mu 0.1: f_m = N_m_1e-6 / N_c = 250/900, 200/900, 9/900
check "damping: f_m mean" "$D" variant lvl 0.1 f_m 0.17
check "damping: iso = z - 3 - n_m" "$D" variant lvl 0.1 iso 0.6
check "damping: n_collapsed (f_m < 0.02)" "$D" variant lvl 0.1 n_collapsed 1
check "damping: n_m_min" "$D" variant lvl 0.1 n_m_min 0
check "damping: n_m_max" "$D" variant lvl 0.1 n_m_max 0.5
check "damping: rattler_fraction" "$D" variant lvl 0.1 rattler_fraction 0.05
check "damping: damp_final from the stamp" "$D" variant lvl 0.1 damp_final 0.05
check "damping: damp_switch_ke from the stamp" "$D" variant lvl 0.1 damp_switch_ke 0.1
# ref mu 0.1 converged r0, r1, r3: z 3.7 3.85 3.5 -> 3.683333; dz = 3.9 - 3.683333
check "damping: dz vs the reference (unpaired)" "$D" variant lvl 0.1 dz 0.2166666667
check "damping: dz_se in quadrature" "$D" variant lvl 0.1 dz_se 0.1166666667
check "damping: reference dz = 0" "$D" variant ref 0.1 dz 0
check "damping: reference dz_se = 0" "$D" variant ref 0.1 dz_se 0
check "damping: cpu_s" "$D" variant ref 0.001 cpu_s 32
check "damping: z_se of two" "$D" variant lvl 0.001 z_se 0.1
cmp -s <(norm "$D") "$here/expected/damping_table.tsv" && ok "damping: the old damping_table.sh's bytes" \
    || { bad "damping: differs from tests/e2e/expected/damping_table.tsv:"; diff <(norm "$D") "$here/expected/damping_table.tsv" | head; }

# ---- error paths -----------------------------------------------------------
CT -o "$tmp/x.tsv" >/dev/null 2>&1; rc=$?
[ $rc = 2 ] && ok "cost: no levels -> exit 2" || bad "cost: no levels -> exit $rc, want 2"
CT -b "$B" -o "$tmp/x.tsv" tol:lvl >/dev/null 2>&1; rc=$?
[ $rc = 3 ] && ok "cost: malformed level -> exit 3" || bad "cost: malformed level -> exit $rc"
CT -b "$B" -o "$tmp/x.tsv" tol:lvl:nosuch 2>"$tmp/err"; rc=$?
{ [ $rc = 3 ] && grep -q 'nosuch/realizations.tsv' "$tmp/err" && [ ! -e "$tmp/x.tsv" ]; } \
    && ok "cost: missing scene -> exit 3, names the file, no output" || bad "cost: missing scene -> exit $rc"
mkdir -p "$B/broken/points/mu_1/p_1"; cp "$B/ref/points/mu_0.1/p_2e-5/stamp.txt" "$B/broken/points/mu_1/p_1/"
cp "$B/ref/events.jsonl" "$B/broken/"
cut -f1-8 "$B/ref/realizations.tsv" > "$B/broken/realizations.tsv"      # no z column
CT -b "$B" -o "$tmp/x.tsv" tol:ref:ref tol:broken:broken 2>"$tmp/err"; rc=$?
{ [ $rc = 3 ] && grep -q "column 'z' is missing" "$tmp/err" && [ -z "$(ls "$tmp"/x.tsv* 2>/dev/null)" ]; } \
    && ok "cost: missing column -> exit 3, no partial output" || bad "cost: missing column -> exit $rc"
DT -b "$B" -o "$tmp/x.tsv" ref broken 2>"$tmp/err"; rc=$?
[ $rc = 3 ] && ok "damping: missing column -> exit 3" || bad "damping: missing column -> exit $rc"
DT -o "$tmp/x.tsv" >/dev/null 2>&1; rc=$?
[ $rc = 2 ] && ok "damping: no scenes -> exit 2" || bad "damping: no scenes -> exit $rc"

# a reference without one of the level's points: named, exit 3, no output
mkdir -p "$B/half"; cp -r "$B/ref/points" "$B/ref/events.jsonl" "$B/half/"
grep -v '^0\.001' "$B/ref/realizations.tsv" > "$B/half/realizations.tsv"
CT -b "$B" -o "$tmp/x.tsv" tol:lvl:half 2>"$tmp/err"; rc=$?
{ [ $rc = 3 ] && grep -q 'reference half has no point mu|p = 0.001|2e-05 of lvl' "$tmp/err" \
  && [ -z "$(ls "$tmp"/x.tsv* 2>/dev/null)" ]; } \
    && ok "cost: reference lacking a point -> exit 3, named, no output" || bad "cost: reference lacking a point -> exit $rc: $(cat "$tmp/err")"
# a realization listed twice at one point is bad input, not counted twice
mkdir -p "$B/dup"; cp -r "$B/ref/points" "$B/ref/events.jsonl" "$B/dup/"
{ cat "$B/ref/realizations.tsv"; grep '^0\.1' "$B/ref/realizations.tsv" | head -1; } > "$B/dup/realizations.tsv"
DT -b "$B" -o "$tmp/x.tsv" dup 2>"$tmp/err"; rc=$?
{ [ $rc = 3 ] && grep -q 'dup/realizations.tsv: realization 0 listed twice at mu = 0.1' "$tmp/err"; } \
    && ok "damping: a realization listed twice -> exit 3, named" || bad "damping: duplicate realization -> exit $rc: $(cat "$tmp/err")"
# the damping_ prefix leaves the variant's name; provenance names each argument
mkdir -p "$B/damping_x"; cp -r "$B/lvl/"* "$B/damping_x/"
DT -b "$B" -o "$tmp/dx.tsv" ref damping_x 2>"$tmp/err" \
    && [ "$(get "$tmp/dx.tsv" variant x mu 0.1 n_real)" = 3 ] && grep -q '^# scene damping_x: code_version: src-aaaa' "$tmp/dx.tsv" \
    && ok "damping: variant damping_x is row 'x', with its provenance" || bad "damping: damping_x row or provenance"
# cost names each scene once in its provenance, level then reference
[ "$(grep -c '^# scene ' "$C")" = 2 ] && [ "$(grep '^# scene ' "$C" | cut -d: -f1 | tr '\n' ' ')" = "# scene lvl # scene ref " ] \
    && ok "cost: one provenance line per scene" || bad "cost: provenance lines: $(grep '^# scene ' "$C" | tr '\n' ';')"
ST_help=$("$ST" --help); rc=$?
[ $rc = 0 ] && grep -q '^usage: jam_study_table cost' <<< "$ST_help" && ok "--help: usage on stdout, exit 0" || bad "--help -> exit $rc"
"$ST" table -o "$tmp/x.tsv" a >/dev/null 2>&1; rc=$?
[ $rc = 2 ] && ok "unknown table kind -> exit 2" || bad "unknown table kind -> exit $rc"

# ---- figures ---------------------------------------------------------------
is_fig() { [ -s "$1.pdf" ] && [ "$(head -c 4 "$1.pdf")" = "%PDF" ] && [ -s "$1.png" ] && [ "$(head -c 4 "$1.png" | tail -c 3)" = "PNG" ]; }
if command -v gnuplot >/dev/null; then
    for f in cost:"$C" damping:"$D"; do
        name=${f%%:*} table=${f#*:}
        if gnuplot -c "$root/figures/$name.gp" "$out/$name" "$table" 2>"$tmp/gp.err" && is_fig "$out/$name" && [ ! -s "$tmp/gp.err" ]; then
            ok "figures/$name.gp draws both files, silently"
        else bad "figures/$name.gp:"; cat "$tmp/gp.err"; fi
    done
else
    bad "gnuplot not installed (figures/cost.gp, damping.gp not checked)"
fi

finish cost_table.sh
