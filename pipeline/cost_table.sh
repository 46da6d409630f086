#!/usr/bin/env bash
# cost_table.sh — the accuracy-vs-cost table of `make cost` (pipeline/cost.mk).
#
# usage: pipeline/cost_table.sh [-b BUILD] -o OUT.tsv SERIES:SCENE:REF...
#   Each SERIES:SCENE:REF is one level of a series (e.g. tol:cost_loose:cost_tight):
#   the scene SCENE, compared with the scene REF (the series' most expensive
#   level).  One output row per argument and per (mu, p) point of SCENE.
# Reads, for every scene named: BUILD/SCENE/realizations.tsv (FORMATS.md §4),
#   BUILD/SCENE/events.jsonl (the last "finish" event of jam_simulate for each
#   packing: steps, cpu_s, wall_s) and BUILD/SCENE/points/*/*/stamp.txt (the
#   physics of each point: tolerances, time step).
# Means and standard errors are over the converged realizations (cost: over
# every packing with a finish event, converged or not: that time was spent).
# Deviations are paired by realization index: d = X(SCENE, r) - X(REF, r) over
# the realizations converged in both.  The cost scenes share seeds, so a
# stopping-rule level is the reference's own trajectory stopped earlier and d
# is its stopping error; for the time step the trajectories differ and d is
# an unpaired difference plus noise.
# Exit: 0 ok, 2 usage, 3 bad input (names the file and the problem).
set -eu -o pipefail
usage() { echo "usage: $0 [-b BUILD] -o OUT.tsv SERIES:SCENE:REF..." >&2; exit 2; }
build=build out=
while getopts "b:o:h" opt; do
    case $opt in b) build=$OPTARG ;; o) out=$OPTARG ;; *) usage ;; esac
done
shift $((OPTIND - 1))
[ -n "$out" ] && [ $# -gt 0 ] || usage
die() { echo "cost_table.sh: $*" >&2; exit 3; }

scenes=()
for a in "$@"; do
    [[ $a =~ ^[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+:[A-Za-z0-9_.-]+$ ]] || die "argument '$a' is not SERIES:SCENE:REF"
    IFS=: read -r _ s r <<< "$a"
    scenes+=("$s" "$r")
done
readarray -t scenes < <(printf '%s\n' "${scenes[@]}" | sort -u)
inputs=()
for s in "${scenes[@]}"; do
    d=$build/$s
    [ -s "$d/realizations.tsv" ] || die "$d/realizations.tsv: missing or empty (run: make SCENE=$s tables)"
    [ -f "$d/events.jsonl" ] || die "$d/events.jsonl: missing (no CPU times for scene $s)"
    st=$(find "$d/points" -name stamp.txt 2>/dev/null | sort)
    [ -n "$st" ] || die "$d/points/*/*/stamp.txt: none (no parameters for scene $s)"
    inputs+=(kind=real "scene=$s" "$d/realizations.tsv" kind=ev "scene=$s" "$d/events.jsonl"
             kind=stamp "scene=$s" $st)
done

tmp=$out.tmp.$$
trap 'rm -f "$tmp"' EXIT
awk -v args="$*" -v build="$build" -f <(cat <<'AWK'
BEGIN { FS = "\t"; OFS = "\t"; bad = 0 }
function key(mu, p) { return sprintf("%.6g|%.6g", mu, p) }
function jnum(line, k,    m) {    # a number field of a flat JSON object
    if (!match(line, "\"" k "\":[^,}]*")) return ""
    m = substr(line, RSTART + length(k) + 3, RLENGTH - length(k) - 3)
    return m
}
function jstr(line, k) {
    if (!match(line, "\"" k "\":\"[^\"]*\"")) return ""
    return substr(line, RSTART + length(k) + 4, RLENGTH - length(k) - 5)
}
function fail(msg) { print "cost_table.sh: " FILENAME ": " msg > "/dev/stderr"; bad = 1; exit 3 }
FNR == 1 { hdr = 0 }
kind == "real" && /^# (input_)?code_version:/ { sub(/^# /, ""); ver[scene] = ver[scene] " " $0; next }
kind == "real" && /^#/ { next }
kind == "real" && !hdr {
    delete col; for (i = 1; i <= NF; i++) col[$i] = i
    split("mu p_target realization converged z n_m phi_pR", need, " ")
    for (i in need) if (!(need[i] in col)) fail("no column " need[i])
    hdr = 1; next
}
kind == "real" {
    if (NF < 5) next
    k = key($col["mu"], $col["p_target"]); r = $col["realization"] + 0
    if (!((scene, k) in npts)) { npts[scene, k] = 1; pts[scene] = pts[scene] " " k; mus[scene, k] = $col["mu"]; ps[scene, k] = $col["p_target"] }
    rs[scene, k] = rs[scene, k] " " r
    conv[scene, k, r] = $col["converged"] + 0
    Z[scene, k, r] = $col["z"]; NM[scene, k, r] = $col["n_m"]; PHI[scene, k, r] = $col["phi_pR"]
    next
}
kind == "ev" {
    if (jstr($0, "event") != "finish" || jstr($0, "tool") != "jam_simulate") next
    st = jnum($0, "steps"); if (st == "") next      # run_step.sh's own finish line
    k = key(jnum($0, "mu"), jnum($0, "p")); r = jnum($0, "realization") + 0
    STEPS[scene, k, r] = st; CPU[scene, k, r] = jnum($0, "cpu_s"); WALL[scene, k, r] = jnum($0, "wall_s")
    next
}
kind == "stamp" {
    split($0, kv, " = ")
    if (FNR == 1) { delete cur }
    cur[kv[1]] = kv[2]
    if (kv[1] == "p_target") {     # last line of a stamp: store its parameters
        k = key(cur["mu"], cur["p_target"])
        for (n in cur) PAR[scene, k, n] = cur[n]
    }
    next
}
function fmt(x) { return (x == "nan" || x == "") ? "nan" : sprintf("%.10g", x) }
# mean and standard error of the n values in v[1..n]
function msd(v, n,    i, s, q) {
    MEAN = "nan"; SE = "nan"
    if (n < 1) return
    s = 0; for (i = 1; i <= n; i++) s += v[i]
    MEAN = s / n
    if (n < 2) return
    q = 0; for (i = 1; i <= n; i++) q += (v[i] - MEAN) ^ 2
    SE = sqrt(q / (n - 1) / n)
}
function par(s, k, name) { return ((s, k, name) in PAR) ? PAR[s, k, name] : "nan" }
END {
    if (bad) exit 3
    print "# tool: cost_table.sh"
    print "# build: " build
    print "# levels: " args
    nv = split(args, A, " ")
    for (a = 1; a <= nv; a++) { split(A[a], t, ":"); for (j = 2; j <= 3; j++) if (!(t[j] in vdone)) { vdone[t[j]] = 1; print "# scene " t[j] ":" ver[t[j]] } }
    print "# col series: -, the series a level belongs to (tol: stopping rule; dt: time step)"
    print "# col level: -, the scene of this level"
    print "# col reference: -, the scene it is compared with (d* columns)"
    print "# col mu: 1, Coulomb friction coefficient"
    print "# col p_target: E<d>, target pressure"
    print "# col tol_force: F_mean, stopping rule: max net force"
    print "# col tol_ke: F_mean delta, stopping rule: KE per grain"
    print "# col hold_steps: steps, stopping rule: steps all criteria must hold"
    print "# col dt_fraction: 1, time step / shortest contact period"
    print "# col n_real: 1, converged realizations"
    print "# col n_dropped: 1, realizations that did not converge (not in the means)"
    print "# col X, X_se (X = z, n_m, phi_pR): mean and standard error over converged realizations"
    print "# col cpu_s, cpu_s_se: s, CPU seconds per packing (jam_simulate finish events), mean and s.e."
    print "# col wall_s: s, wall seconds per packing, mean"
    print "# col steps, steps_se: steps, time steps per packing, mean and s.e."
    print "# col n_paired: 1, realizations converged in both level and reference"
    print "# col dX, dX_se (X = z, n_m, phi_pR): mean and s.e. of X(level, r) - X(reference, r) over paired r"
    print "series", "level", "reference", "mu", "p_target", "tol_force", "tol_ke", "hold_steps", "dt_fraction", \
          "n_real", "n_dropped", "z", "z_se", "n_m", "n_m_se", "phi_pR", "phi_pR_se", \
          "cpu_s", "cpu_s_se", "wall_s", "steps", "steps_se", "n_paired", \
          "dz", "dz_se", "dn_m", "dn_m_se", "dphi_pR", "dphi_pR_se"
    # rows: series (in order of first mention), then points (ascending mu,
    # then p), then the series' levels in the order given, so that one
    # (series, point) curve is a run of consecutive rows
    na = split(args, A, " "); nser = 0
    for (a = 1; a <= na; a++) {
        split(A[a], t, ":")
        if (!(t[1] in sid)) { sid[t[1]] = ++nser; SER[nser] = t[1]; spts[t[1]] = "" }
        np = split(pts[t[2]], P, " ")
        for (i = 1; i <= np; i++) if (!((t[1], P[i]) in sp)) { sp[t[1], P[i]] = 1; spts[t[1]] = spts[t[1]] " " P[i] }
    }
    for (q = 1; q <= nser; q++) {
        ser = SER[q]
        np = split(spts[ser], P, " ")
        for (i = 2; i <= np; i++) for (j = i; j > 1; j--) {
            split(P[j], u, "|"); split(P[j - 1], w, "|")
            if (u[1] + 0 < w[1] + 0 || (u[1] + 0 == w[1] + 0 && u[2] + 0 < w[2] + 0)) { x = P[j]; P[j] = P[j - 1]; P[j - 1] = x }
        }
        for (i = 1; i <= np; i++)
            for (a = 1; a <= na; a++) {
                split(A[a], t, ":")
                if (t[1] == ser && ((t[2], P[i]) in npts)) row(ser, t[2], t[3], P[i])
            }
    }
}
# one output row: level s of series ser at point k, compared with ref
function row(ser, s, ref, k,    nr, R, j, r, nc, nd, nt, wsum, vz, vn, vp, vc, vs, m, dz, dn, dp, line) {
    nr = split(rs[s, k], R, " ")
    nc = 0; nd = 0; nt = 0; wsum = 0
    for (j = 1; j <= nr; j++) {
        r = R[j]
        if (conv[s, k, r]) { nc++; vz[nc] = Z[s, k, r]; vn[nc] = NM[s, k, r]; vp[nc] = PHI[s, k, r] }
        else nd++
        if ((s, k, r) in CPU) { nt++; vc[nt] = CPU[s, k, r]; vs[nt] = STEPS[s, k, r]; wsum += WALL[s, k, r] }
    }
    line = ser OFS s OFS ref OFS fmt(mus[s, k]) OFS fmt(ps[s, k]) OFS fmt(par(s, k, "tol_force")) OFS \
           fmt(par(s, k, "tol_ke")) OFS fmt(par(s, k, "hold_steps")) OFS fmt(par(s, k, "dt_fraction")) OFS nc OFS nd
    msd(vz, nc); line = line OFS fmt(MEAN) OFS fmt(SE)
    msd(vn, nc); line = line OFS fmt(MEAN) OFS fmt(SE)
    msd(vp, nc); line = line OFS fmt(MEAN) OFS fmt(SE)
    msd(vc, nt); line = line OFS fmt(MEAN) OFS fmt(SE)
    line = line OFS (nt ? fmt(wsum / nt) : "nan")
    msd(vs, nt); line = line OFS fmt(MEAN) OFS fmt(SE)
    if (!((ref, k) in npts)) {
        print "cost_table.sh: reference " ref " has no point mu|p = " k " of " s > "/dev/stderr"; exit 3
    }
    m = 0
    for (j = 1; j <= nr; j++) {
        r = R[j]
        if (conv[s, k, r] && ((ref, k, r) in conv) && conv[ref, k, r]) {
            m++; dz[m] = Z[s, k, r] - Z[ref, k, r]; dn[m] = NM[s, k, r] - NM[ref, k, r]; dp[m] = PHI[s, k, r] - PHI[ref, k, r]
        }
    }
    line = line OFS m
    msd(dz, m); line = line OFS fmt(MEAN) OFS fmt(SE)
    msd(dn, m); line = line OFS fmt(MEAN) OFS fmt(SE)
    msd(dp, m); line = line OFS fmt(MEAN) OFS fmt(SE)
    print line
}
AWK
) "${inputs[@]}" > "$tmp"
mv "$tmp" "$out"
trap - EXIT
