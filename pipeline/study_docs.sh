#!/usr/bin/env bash
# study_docs.sh cost|damping TABLE.tsv — a study table (jam_study_table,
# pipeline/cost.mk) as the Markdown table of docs/STUDIES.md (a renderer of
# `make docs`, pipeline/render_docs.sh).  Mean ± s.e. over converged
# realizations; "(k of n)" where some did not converge; CPU s per packing.
#   cost     μ, level, z, n_m, φ₊R, CPU s, Δz, Δn_m, Δφ₊R (paired against the
#            series' reference, "ref" on its own row); the tol series first
#   damping  variant (its drags γ·t_c as the stamps have them), μ, z, n_m,
#            f_m, φ₊R, z − 3 − n_m, CPU s
# Exit: 0 ok, 2 usage, 3 a column missing.
set -euo pipefail
[ $# -eq 2 ] && { [ "$1" = cost ] || [ "$1" = damping ]; } && [ -r "$2" ] \
    || { echo "usage: study_docs.sh cost|damping TABLE.tsv" >&2; exit 2; }
awk -F'\t' -v kind="$1" -v file="$2" -v tool=study_docs.sh -f pipeline/docs_fmt.awk -f /dev/fd/3 "$2" 3<<'AWK'
/^#/ { next }
!h {
    for (i = 1; i <= NF; i++) c[$i] = i; h = 1
    if (kind == "cost") {
        need("series level reference mu n_real n_dropped z z_se n_m n_m_se phi_pR phi_pR_se cpu_s dz dz_se dn_m dn_m_se dphi_pR dphi_pR_se dt_fraction")
        print "| μ | level | z | n_m | φ₊R | CPU s | Δz | Δn_m | Δφ₊R |"
        print "|---|---|---|---|---|---|---|---|---|"
    } else {
        need("variant mu damp_initial damp_final damp_switch_ke n_real n_dropped z z_se n_m n_m_se f_m f_m_se phi_pR phi_pR_se iso iso_se cpu_s")
        print "| variant (γ·t_c) | μ | z | n_m | f_m | φ₊R | z − 3 − n_m | CPU s |"
        print "|---|---|---|---|---|---|---|---|"
    }
    next
}
kind == "cost" {
    lvl = v("level"); sub(/^cost_/, "", lvl)
    if (v("series") == "dt") lvl = "dt " v("dt_fraction") (lvl == "default" ? " (default)" : "")
    ref = v("level") == v("reference")
    printf "| %s | %s | %s | %s | %s | %.1f | %s | %s | %s |\n", num(v("mu")), lvl,
        conv(pm(v("z"), v("z_se"), "%.3f")), pm(v("n_m"), v("n_m_se"), "%.3f"), pm(v("phi_pR"), v("phi_pR_se"), "%.4f"),
        v("cpu_s"), ref ? "ref" : dpm(v("dz"), v("dz_se"), "%.3f"), ref ? "ref" : dpm(v("dn_m"), v("dn_m_se"), "%.3f"),
        ref ? "ref" : dpm(v("dphi_pR"), v("dphi_pR_se"), "%.4f")
}
kind == "damping" {
    g = v("damp_initial") == v("damp_final") ? sprintf("%.3g", v("damp_initial")) : \
        sprintf("%.3g → %.3g once KE/N < %sp", v("damp_initial"), v("damp_final"), num(v("damp_switch_ke")))
    label = v("variant") == last ? "" : v("variant") " " g; last = v("variant")
    printf "| %s | %s | %s | %s | %s | %s | %s | %.1f |\n", label, num(v("mu")),
        conv(pm(v("z"), v("z_se"), "%.3f")), pm(v("n_m"), v("n_m_se"), "%.3f"), pm(v("f_m"), v("f_m_se"), "%.3f"),
        pm(v("phi_pR"), v("phi_pR_se"), "%.4f"), pm(v("iso"), v("iso_se"), "%.3f"), v("cpu_s")
}
END { if (bad) exit 3 }
AWK
