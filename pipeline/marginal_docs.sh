#!/usr/bin/env bash
# marginal_docs.sh KIND TABLE.tsv — a table of the marginal-line study
# (pipeline/marginal.mk) as the Markdown of docs/STUDIES.md (a renderer of
# `make docs`, pipeline/render_docs.sh).  Mean ± s.e. over converged
# realizations; Δ: the paired difference from the scene's reference.
#   screen  marginal.tsv: scene, μ, p, n, d (counted rule, m >= 1 - 1e-6),
#           Δd, Δz, Δn_m, the CPU per packing against the reference
#   rules   marginal.tsv: scene, μ, p, d and Δd under the rules 1e-6, 1e-4,
#           1e-2 and the jump of C(m)
#   zero    <scene>_zero.tsv (jam_protocol_table --zero): per protocol and μ
#           the p -> 0 limits z₀ and d₀ under the same rules ("default":
#           the reference's row, whose differences are 0)
#   cone    cone.tsv (pipeline/cone_summary.sh): per traced run and damping
#           stage, the contacts on the cone at its start and end, those
#           within 1% at its end, the largest loss in one trace interval, the
#           share of the 5 largest losses (and, where the table has them,
#           the most on the cone at one line and the contacts at the
#           stage's start and end)
#   spread  marginal_size_realizations.tsv (pipeline/marginal_size.sh): per
#           scene the converged packings and the range (least – most) of
#           n_m per packing under the counted rule and by the jump
#   size    marginal.tsv marginal_size.tsv ... (several tables): the rows
#           of marginal_n<N>_<protocol> at mu = 0.1, p = 2e-5, by protocol
#           and N: packings, z, n_m, d counted and by the jump, and each d's
#           change from the protocol's next smaller N (independent packings:
#           the s.e. of the two in quadrature)
# Exit: 0 ok, 2 usage, 3 a column missing.
set -euo pipefail
readable() { local t; for t; do [ -r "$t" ] || return 1; done; }
case "${1:-}" in screen|rules|zero|cone|spread) [ $# -eq 2 ] ;; size) [ $# -ge 2 ] ;; *) false ;; esac &&
    readable "${@:2}" || { echo "usage: marginal_docs.sh screen|rules|zero|cone|spread TABLE.tsv | size TABLE.tsv..." >&2; exit 2; }
awk -F'\t' -v kind="$1" -v file="$2" -v tool=marginal_docs.sh \
    -f pipeline/docs_fmt.awk -f /dev/fd/3 "${@:2}" 3<<'AWK'
function name(s) { sub(/^marginal_/, "", s); return s }
function both(x, se, dx, dse) { return pm(x, se, "%.3f") " (" dpm(dx, dse, "%.3f") ")" }
FNR == 1 { h = 0; file = FILENAME }
/^#/ { next }
!h {
    split("", c)
    for (i = 1; i <= NF; i++) c[$i] = i; h = 1
    if (printed++) { if (kind == "size") need("scene N mu p_target n_real z z_se n_m n_m_se d d_se d_jump d_jump_se"); next }
    if (kind == "size") {
        need("scene N mu p_target n_real z z_se n_m n_m_se d d_se d_jump d_jump_se")
        print "| protocol | N | packings | z | n_m (counted) | d, counted | change from the N before | d, jump of C(m) | change from the N before |"
        print "|---|---|---|---|---|---|---|---|---|"
    } else if (kind == "screen") {
        need("scene mu p_target n_real n_dropped d d_se dd dd_se dz dz_se dn_m dn_m_se cpu_s cpu_ratio")
        print "| scene | μ | p | n | d | Δd | Δz | Δn_m | CPU s | CPU ÷ ref |"
        print "|---|---|---|---|---|---|---|---|---|---|"
    } else if (kind == "rules") {
        need("scene mu p_target d_e1e-6 d_e1e-6_se dd_e1e-6 dd_e1e-6_se d_e1e-4 d_e1e-4_se dd_e1e-4 dd_e1e-4_se d_e1e-2 d_e1e-2_se dd_e1e-2 dd_e1e-2_se d_jump d_jump_se dd_jump dd_jump_se")
        print "| scene | μ | p | d, ε = 10⁻⁶ (counted) | d, ε = 10⁻⁴ | d, ε = 10⁻² | d, jump of C(m) |"
        print "|---|---|---|---|---|---|---|"
    } else if (kind == "spread") {
        need("scene N converged n_m_e1e-6 n_m_jump")
        print "| scene | N | packings | n_m per packing, ε = 10⁻⁶ (counted): least – most | by the jump of C(m): least – most |"
        print "|---|---|---|---|---|"
    } else if (kind == "cone") {
        need("trace stage steps on_start on_end near_end max_loss top5_share")
        rise = ("on_max" in c)   # (a table of before the columns on_max, contacts_*: without them)
        if (rise) need("on_max contacts_start contacts_end")
        print "| run | stage | steps | on the cone at its start | at its end | within 1% at its end | largest loss | share of the 5 largest |" \
              (rise ? " most on the cone at once | contacts, start → end |" : "")
        print "|---|---|---|---|---|---|---|---|" (rise ? "---|---|" : "")
    } else {
        need("N mu z0 z0_se dd0 dz0 d_e1e-6_0 d_e1e-6_0_se d_e1e-2_0 d_e1e-2_0_se d_jump0 d_jump0_se")
        print "| protocol | N | μ | z₀ | d₀, ε = 10⁻⁶ (counted) | d₀, ε = 10⁻² | d₀, jump of C(m) |"
        print "|---|---|---|---|---|---|---|"
    }
    next
}
kind == "screen" {
    printf "| %s | %s | %s | %s | %s | %s | %s | %s | %.1f | %s |\n", name(v("scene")), num(v("mu")), num(v("p_target")),
        v("n_real") (v("n_dropped") > 0 ? " of " v("n_real") + v("n_dropped") : ""), pm(v("d"), v("d_se"), "%.3f"),
        dpm(v("dd"), v("dd_se"), "%.3f"), dpm(v("dz"), v("dz_se"), "%.3f"), dpm(v("dn_m"), v("dn_m_se"), "%.3f"),
        v("cpu_s"), v("cpu_ratio") == "nan" ? "—" : sprintf("%.2f", v("cpu_ratio"))
}
kind == "rules" {
    printf "| %s | %s | %s | %s | %s | %s | %s |\n", name(v("scene")), num(v("mu")), num(v("p_target")),
        both(v("d_e1e-6"), v("d_e1e-6_se"), v("dd_e1e-6"), v("dd_e1e-6_se")),
        both(v("d_e1e-4"), v("d_e1e-4_se"), v("dd_e1e-4"), v("dd_e1e-4_se")),
        both(v("d_e1e-2"), v("d_e1e-2_se"), v("dd_e1e-2"), v("dd_e1e-2_se")),
        both(v("d_jump"), v("d_jump_se"), v("dd_jump"), v("dd_jump_se"))
}
function range(s, lo, hi) { return (s in lo) ? sprintf("%.3f – %.3f", lo[s], hi[s]) : "—" }
function widen(s, x, lo, hi) {   # the range lo[s]..hi[s] widened to hold x ("nan": left as it is)
    if (x == "nan") return
    if (!(s in lo) || x + 0 < lo[s]) lo[s] = x + 0
    if (!(s in hi) || x + 0 > hi[s]) hi[s] = x + 0
}
kind == "spread" && v("converged") == 1 {
    s = v("scene")
    if (!(s in np)) { order[++ns] = s; nof[s] = v("N") }
    np[s]++
    widen(s, v("n_m_e1e-6"), lo, hi); widen(s, v("n_m_jump"), jlo, jhi)
}
END {
    if (kind == "spread" && !bad) for (k = 1; k <= ns; k++) { s = order[k]
        printf "| %s | %d | %d | %s | %s |\n", name(s), nof[s], np[s], range(s, lo, hi), range(s, jlo, jhi) }
}
kind == "size" && v("scene") ~ /^marginal_n[0-9]+_(default|literal)$/ && v("mu") == 0.1 && v("p_target") == 2e-5 {
    pr = v("scene"); sub(/^marginal_n[0-9]+_/, "", pr)
    if (v("scene") in seen) next             # a scene in two tables once
    seen[v("scene")] = 1
    k = ++ns_of[pr]
    row[pr, k] = sprintf("%d\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s", v("n_real"), v("z"), v("z_se"), v("n_m"),
                         v("n_m_se"), v("d"), v("d_se"), v("d_jump"), v("d_jump_se"), v("N"))
    size[pr, k] = v("N") + 0
}
function diff(a, sa, b, sb) { return (a == "" ? "—" : dpm(b - a, sqrt(sa * sa + sb * sb), "%.3f")) }
END {
    if (kind == "size" && !bad) {
        split("default literal", prs, " ")
        for (q = 1; q <= 2; q++) { pr = prs[q]; n = ns_of[pr]
            for (i = 1; i <= n; i++) at[i] = i
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)   # by N, ascending
                if (size[pr, at[j]] < size[pr, at[i]]) { t = at[i]; at[i] = at[j]; at[j] = t }
            pd = pds = pj = pjs = ""
            for (i = 1; i <= n; i++) {
                split(row[pr, at[i]], r, "\t")
                printf "| %s | %d | %d | %s | %s | %s | %s | %s | %s |\n", pr, r[10], r[1], pm(r[2], r[3], "%.3f"),
                    pm(r[4], r[5], "%.3f"), pm(r[6], r[7], "%.3f"), diff(pd, pds, r[6], r[7]),
                    pm(r[8], r[9], "%.3f"), diff(pj, pjs, r[8], r[9])
                pd = r[6]; pds = r[7]; pj = r[8]; pjs = r[9]
            }
        }
    }
}
kind == "cone" {
    st = v("stage") == 3 ? "3 (no drag)" : v("stage") == 1 ? "1 (quench)" : v("stage")
    printf "| %s | %s | %d | %d | %d | %d | %d | %s |%s\n", v("trace"), st, v("steps"), v("on_start"), v("on_end"),
        v("near_end"), v("max_loss"), v("top5_share") == "nan" ? "—" : sprintf("%.2f", v("top5_share")),
        rise ? sprintf(" %d | %d → %d |", v("on_max"), v("contacts_start"), v("contacts_end")) : ""
}
kind == "zero" {
    ref = v("dd0") == 0 && v("dz0") == 0
    printf "| %s | %d | %s | %s | %s | %s | %s |\n", ref ? "default" : "literal", v("N"), num(v("mu")),
        pm(v("z0"), v("z0_se"), "%.3f"), pm(v("d_e1e-6_0"), v("d_e1e-6_0_se"), "%.3f"),
        pm(v("d_e1e-2_0"), v("d_e1e-2_0_se"), "%.3f"), pm(v("d_jump0"), v("d_jump0_se"), "%.3f")
}
AWK
