#!/usr/bin/env bash
# protocol_docs.sh KIND TABLE.tsv [P] — a table of the protocol study
# (jam_protocol_table, jam_protocol_trend; pipeline/protocol.mk) as the
# Markdown of docs/STUDIES.md (a renderer of `make docs`,
# pipeline/render_docs.sh).  Mean ± s.e. over converged realizations.
#   rate | drag   μ, p, ω₀ (rate) or γ·t_c (drag), d = z − 3 − n_m, Δd (paired,
#                 against the default; "ref" on its row), z, n_m, φ₊R, Δφ₊R,
#                 realizations, realizations needed for s.e.(d) ≤ 0.03, CPU s
#   trend         μ, p, the change of d, z, n_m, φ₊R per decade of the parameter
#   size P        the rows at p = P: μ, N, d, Δd (unpaired, against the size
#                 series' reference), z, n_m, φ₊R, realizations, CPU s
#   size_zero     μ, N, the p → 0 values d₀, z₀, n_m₀, φ₊R₀ and Δd₀
# Exit: 0 ok, 2 usage, 3 a column missing.
set -euo pipefail
case "${1:-}" in rate|drag|trend|size_zero) [ $# -eq 2 ] ;; size) [ $# -eq 3 ] ;; *) false ;; esac && [ -r "$2" ] \
    || { echo "usage: protocol_docs.sh rate|drag|trend|size_zero TABLE.tsv | size TABLE.tsv P" >&2; exit 2; }
awk -F'\t' -v kind="$1" -v file="$2" -v P="${3:-}" -v tool=protocol_docs.sh \
    -f pipeline/docs_fmt.awk -f /dev/fd/3 "$2" 3<<'AWK'
function isref() { return v("dd") == 0 && v("dd_se") == 0 && v("dz_se") == 0 && v("dphi_pR_se") == 0 }
/^#/ { next }
!h {
    for (i = 1; i <= NF; i++) c[$i] = i; h = 1
    if (kind == "rate" || kind == "drag") {
        need("mu p_target omega0 damp_final n_real n_dropped d d_se dd dd_se z z_se n_m n_m_se phi_pR phi_pR_se dphi_pR dphi_pR_se n_real_needed cpu_s")
        print "| μ | p | " (kind == "rate" ? "ω₀ t₀" : "γ·t_c") " | d | Δd | z | n_m | φ₊R | Δφ₊R | n | needed | CPU s |"
        print "|---|---|---|---|---|---|---|---|---|---|---|---|"
    } else if (kind == "trend") {
        need("mu p_target x_ref n_levels d_slope d_slope_se d_chi2_dof z_slope z_slope_se n_m_slope n_m_slope_se phi_pR_slope phi_pR_slope_se")
        print "| μ | p | levels | d per decade | χ²/dof of d | z per decade | n_m per decade | φ₊R per decade |"
        print "|---|---|---|---|---|---|---|---|"
    } else if (kind == "size") {
        need("N mu p_target n_real n_dropped d d_se dd dd_se z z_se n_m n_m_se phi_pR phi_pR_se cpu_s")
        print "| μ | N | d | Δd | z | n_m | φ₊R | n | CPU s |"
        print "|---|---|---|---|---|---|---|---|---|"
    } else {
        need("N mu d_fit d0 d0_se dd0 dd0_se z0 z0_se dz0 n_m0 n_m0_se phi_pR0 phi_pR0_se")
        print "| μ | N | d₀ | Δd₀ | z₀ | n_m₀ | φ₊R₀ |"
        print "|---|---|---|---|---|---|---|"
    }
    next
}
kind == "rate" || kind == "drag" {
    r = isref()
    printf "| %s | %s | %g | %s | %s | %s | %s | %s | %s | %s | %d | %.1f |\n", num(v("mu")), num(v("p_target")),
        kind == "rate" ? v("omega0") : v("damp_final"), pm(v("d"), v("d_se"), "%.3f"),
        r ? "ref" : dpm(v("dd"), v("dd_se"), "%.3f"), conv(pm(v("z"), v("z_se"), "%.3f")),
        pm(v("n_m"), v("n_m_se"), "%.3f"), pm(v("phi_pR"), v("phi_pR_se"), "%.4f"),
        r ? "ref" : dpm(v("dphi_pR"), v("dphi_pR_se"), "%.4f"), v("n_real"), v("n_real_needed"), v("cpu_s")
}
kind == "trend" {
    printf "| %s | %s | %d | %s | %s | %s | %s | %s |\n", num(v("mu")), num(v("p_target")), v("n_levels"),
        dpm(v("d_slope"), v("d_slope_se"), "%.3f"), v("d_chi2_dof") == "nan" ? "—" : sprintf("%.2f", v("d_chi2_dof")),
        dpm(v("z_slope"), v("z_slope_se"), "%.3f"), dpm(v("n_m_slope"), v("n_m_slope_se"), "%.3f"),
        dpm(v("phi_pR_slope"), v("phi_pR_slope_se"), "%.4f")
}
kind == "size" && v("p_target") + 0 == P + 0 {
    r = v("dd") == 0 && v("dz") == 0 && v("dn_m") == 0 && v("dphi_pR") == 0
    printf "| %s | %d | %s | %s | %s | %s | %s | %s | %.1f |\n", num(v("mu")), v("N"), pm(v("d"), v("d_se"), "%.3f"),
        r ? "ref" : dpm(v("dd"), v("dd_se"), "%.3f"), conv(pm(v("z"), v("z_se"), "%.3f")), pm(v("n_m"), v("n_m_se"), "%.3f"),
        pm(v("phi_pR"), v("phi_pR_se"), "%.4f"), v("n_real"), v("cpu_s")
}
kind == "size_zero" {
    printf "| %s | %d | %s | %s | %s | %s | %s |\n", num(v("mu")), v("N"), pm(v("d0"), v("d0_se"), "%.3f"),
        v("dd0") == 0 && v("dz0") == 0 ? "ref" : dpm(v("dd0"), v("dd0_se"), "%.3f"), pm(v("z0"), v("z0_se"), "%.3f"), pm(v("n_m0"), v("n_m0_se"), "%.3f"),
        pm(v("phi_pR0"), v("phi_pR0_se"), "%.4f")
}
END { if (bad) exit 3 }
AWK
