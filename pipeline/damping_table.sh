#!/usr/bin/env bash
# damping_table.sh — the damping-sensitivity table of `make damping` (pipeline/cost.mk).
#
# usage: pipeline/damping_table.sh [-b BUILD] -o OUT.tsv REF_SCENE [SCENE...]
#   One output row per scene (variant) and per (mu, p) point of it, the first
#   scene (REF_SCENE) included; d* columns compare each row with REF_SCENE at
#   the same (mu, p) (difference of the means; s.e. in quadrature: different
#   damping means different trajectories, so nothing is paired).
# Reads, for every scene: BUILD/SCENE/realizations.tsv (FORMATS.md §4),
#   BUILD/SCENE/events.jsonl (last jam_simulate "finish" event per packing:
#   steps, cpu_s) and BUILD/SCENE/points/*/*/stamp.txt (damping parameters).
# Means and standard errors over converged realizations; cost over every
# packing with a finish event.
# Exit: 0 ok, 2 usage, 3 bad input (names the file and the problem).
set -eu -o pipefail
usage() { echo "usage: $0 [-b BUILD] -o OUT.tsv REF_SCENE [SCENE...]" >&2; exit 2; }
build=build out=
while getopts "b:o:h" opt; do
    case $opt in b) build=$OPTARG ;; o) out=$OPTARG ;; *) usage ;; esac
done
shift $((OPTIND - 1))
[ -n "$out" ] && [ $# -gt 0 ] || usage
die() { echo "damping_table.sh: $*" >&2; exit 3; }

inputs=()
for s in "$@"; do
    [[ $s =~ ^[A-Za-z0-9_.-]+$ ]] || die "'$s' is not a scene name"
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
function jnum(line, k) {          # a number field of a flat JSON object
    if (!match(line, "\"" k "\":[^,}]*")) return ""
    return substr(line, RSTART + length(k) + 3, RLENGTH - length(k) - 3)
}
function jstr(line, k) {
    if (!match(line, "\"" k "\":\"[^\"]*\"")) return ""
    return substr(line, RSTART + length(k) + 4, RLENGTH - length(k) - 5)
}
function fail(msg) { print "damping_table.sh: " FILENAME ": " msg > "/dev/stderr"; bad = 1; exit 3 }
FNR == 1 { hdr = 0 }
kind == "real" && /^# (input_)?code_version:/ { sub(/^# /, ""); ver[scene] = ver[scene] " " $0; next }
kind == "real" && /^#/ { next }
kind == "real" && !hdr {
    delete col; for (i = 1; i <= NF; i++) col[$i] = i
    split("mu p_target realization converged N_c z n_m phi_pR rattler_fraction N_m_1e-6", need, " ")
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
    RAT[scene, k, r] = $col["rattler_fraction"]
    FM[scene, k, r] = $col["N_c"] > 0 ? $col["N_m_1e-6"] / $col["N_c"] : "nan"
    next
}
kind == "ev" {
    if (jstr($0, "event") != "finish" || jstr($0, "tool") != "jam_simulate") next
    st = jnum($0, "steps"); if (st == "") next      # run_step.sh's own finish line
    k = key(jnum($0, "mu"), jnum($0, "p")); r = jnum($0, "realization") + 0
    STEPS[scene, k, r] = st; CPU[scene, k, r] = jnum($0, "cpu_s")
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
function msd(v, n,    i, s, q) {  # mean and standard error of v[1..n]
    MEAN = "nan"; SE = "nan"
    if (n < 1) return
    s = 0; for (i = 1; i <= n; i++) s += v[i]
    MEAN = s / n
    if (n < 2) return
    q = 0; for (i = 1; i <= n; i++) q += (v[i] - MEAN) ^ 2
    SE = sqrt(q / (n - 1) / n)
}
function par(s, k, name) { return ((s, k, name) in PAR) ? PAR[s, k, name] : "nan" }
function diff(a, ase, b, bse) {   # DIFF, DIFF_SE of a - b
    DIFF = (a == "nan" || b == "nan") ? "nan" : a - b
    DIFF_SE = (ase == "nan" || bse == "nan") ? "nan" : sqrt(ase ^ 2 + bse ^ 2)
}
# summary of scene s at point k into S[s, k, name]
function summarize(s, k,    nr, R, j, r, nc, nd, nt, nz, vz, vn, vf, vp, vi, va, vc, vs, lo, hi) {
    nr = split(rs[s, k], R, " ")
    nc = 0; nd = 0; nt = 0; nz = 0; lo = "nan"; hi = "nan"
    for (j = 1; j <= nr; j++) {
        r = R[j]
        if (conv[s, k, r]) {
            nc++; vz[nc] = Z[s, k, r]; vn[nc] = NM[s, k, r]; vf[nc] = FM[s, k, r]; vp[nc] = PHI[s, k, r]
            vi[nc] = Z[s, k, r] - 3 - NM[s, k, r]; va[nc] = RAT[s, k, r]
            if (FM[s, k, r] < 0.02) nz++
            if (lo == "nan" || NM[s, k, r] < lo) lo = NM[s, k, r]
            if (hi == "nan" || NM[s, k, r] > hi) hi = NM[s, k, r]
        } else nd++
        if ((s, k, r) in CPU) { nt++; vc[nt] = CPU[s, k, r]; vs[nt] = STEPS[s, k, r] }
    }
    S[s, k, "n_real"] = nc; S[s, k, "n_dropped"] = nd; S[s, k, "n_collapsed"] = nz
    S[s, k, "n_m_min"] = lo; S[s, k, "n_m_max"] = hi
    msd(vz, nc); S[s, k, "z"] = MEAN; S[s, k, "z_se"] = SE
    msd(vn, nc); S[s, k, "n_m"] = MEAN; S[s, k, "n_m_se"] = SE
    msd(vf, nc); S[s, k, "f_m"] = MEAN; S[s, k, "f_m_se"] = SE
    msd(vp, nc); S[s, k, "phi_pR"] = MEAN; S[s, k, "phi_pR_se"] = SE
    msd(vi, nc); S[s, k, "iso"] = MEAN; S[s, k, "iso_se"] = SE
    msd(va, nc); S[s, k, "rattler_fraction"] = MEAN; S[s, k, "rattler_fraction_se"] = SE
    msd(vc, nt); S[s, k, "cpu_s"] = MEAN; S[s, k, "cpu_s_se"] = SE
    msd(vs, nt); S[s, k, "steps"] = MEAN; S[s, k, "steps_se"] = SE
}
END {
    if (bad) exit 3
    ns = split(args, A, " "); ref = A[1]
    print "# tool: damping_table.sh"
    print "# build: " build
    print "# scenes: " args
    print "# reference: " ref
    for (a = 1; a <= ns; a++) print "# scene " A[a] ":" ver[A[a]]
    print "# col variant: -, the scene without its damping_ prefix"
    print "# col mu: 1, Coulomb friction coefficient"
    print "# col p_target: E<d>, target pressure"
    print "# col damp_initial, damp_final: 1/t_c, global drag gamma*t_c while forming / in the quench stage"
    print "# col damp_switch_ke: p, quench stage once KE/N < damp_switch_ke * p_target"
    print "# col n_real, n_dropped: 1, converged realizations / not converged (not in the means)"
    print "# col X, X_se: mean and standard error over converged realizations of"
    print "#   z (contact number), n_m (N_m/N_i), f_m (N_m/N_c: fraction of network contacts at the"
    print "#   Coulomb cap, m >= 1 - 1e-6), phi_pR, iso (z - 3 - n_m: distance above the marginal line),"
    print "#   rattler_fraction"
    print "# col n_collapsed: 1, converged realizations with f_m < 0.02 (no jump at m = 1)"
    print "# col n_m_min, n_m_max: 1, smallest and largest n_m of a converged realization"
    print "# col cpu_s, cpu_s_se: s, CPU seconds per packing (jam_simulate finish events)"
    print "# col steps, steps_se: steps, time steps per packing"
    print "# col dX, dX_se (X = z, n_m, f_m, phi_pR): mean X minus that of the reference at the same point"
    print "variant", "mu", "p_target", "damp_initial", "damp_final", "damp_switch_ke", "n_real", "n_dropped", \
          "z", "z_se", "n_m", "n_m_se", "f_m", "f_m_se", "phi_pR", "phi_pR_se", "iso", "iso_se", \
          "rattler_fraction", "rattler_fraction_se", "n_collapsed", "n_m_min", "n_m_max", \
          "cpu_s", "cpu_s_se", "steps", "steps_se", "dz", "dz_se", "dn_m", "dn_m_se", "df_m", "df_m_se", "dphi_pR", "dphi_pR_se"
    for (a = 1; a <= ns; a++) {
        s = A[a]
        np = split(pts[s], P, " ")
        for (i = 2; i <= np; i++) for (j = i; j > 1; j--) {     # ascending mu, then p
            split(P[j], u, "|"); split(P[j - 1], w, "|")
            if (u[1] + 0 < w[1] + 0 || (u[1] + 0 == w[1] + 0 && u[2] + 0 < w[2] + 0)) { x = P[j]; P[j] = P[j - 1]; P[j - 1] = x }
        }
        for (i = 1; i <= np; i++) {
            k = P[i]
            summarize(s, k)
            if ((ref, k) in npts) summarize(ref, k)
            v = s; sub(/^damping_/, "", v)
            line = v OFS fmt(mus[s, k]) OFS fmt(ps[s, k]) OFS fmt(par(s, k, "damp_initial")) OFS \
                   fmt(par(s, k, "damp_final")) OFS fmt(par(s, k, "damp_switch_ke")) OFS S[s, k, "n_real"] OFS S[s, k, "n_dropped"]
            split("z n_m f_m phi_pR iso rattler_fraction", X, " ")
            for (x = 1; x <= 6; x++) line = line OFS fmt(S[s, k, X[x]]) OFS fmt(S[s, k, X[x] "_se"])
            line = line OFS S[s, k, "n_collapsed"] OFS fmt(S[s, k, "n_m_min"]) OFS fmt(S[s, k, "n_m_max"])
            line = line OFS fmt(S[s, k, "cpu_s"]) OFS fmt(S[s, k, "cpu_s_se"]) OFS fmt(S[s, k, "steps"]) OFS fmt(S[s, k, "steps_se"])
            for (x = 1; x <= 4; x++) {
                if (s == ref) { DIFF = 0; DIFF_SE = 0 }
                else if ((ref, k) in npts) diff(S[s, k, X[x]], S[s, k, X[x] "_se"], S[ref, k, X[x]], S[ref, k, X[x] "_se"])
                else { DIFF = "nan"; DIFF_SE = "nan" }
                line = line OFS fmt(DIFF) OFS fmt(DIFF_SE)
            }
            print line
        }
    }
}
AWK
) "${inputs[@]}" > "$tmp"
mv "$tmp" "$out"
trap - EXIT
