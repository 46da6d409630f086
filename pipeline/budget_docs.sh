#!/usr/bin/env bash
# budget_docs.sh knobs|stat BUDGET.tsv — the error budget (jam_budget,
# pipeline/budget.mk) as the Markdown of docs/STUDIES.md (a renderer of
# `make docs`, pipeline/render_docs.sh).
#   knobs  the headlines a knob was measured for: knob, setting against its
#          reference, the point, the shift ± s.e., the CPU ratio, and the
#          verdict against the paper's bar t: "below t" (|shift| + 2 s.e. ≤ t),
#          "above t" (|shift| − 2 s.e. > t), else "< bound, undecided"
#   stat   every headline: t, the statistical error e at the realizations
#          run, the realizations needed for e ≤ t and e ≤ t/3 with their
#          CPU-hours, and the shifts of the other p → 0 fit ranges
# Exit: 0 ok, 2 usage, 3 a column missing.
set -euo pipefail
[ $# -eq 2 ] && { [ "$1" = knobs ] || [ "$1" = stat ]; } && [ -r "$2" ] \
    || { echo "usage: budget_docs.sh knobs|stat BUDGET.tsv" >&2; exit 2; }
awk -F'\t' -v kind="$1" -v file="$2" -v tool=budget_docs.sh \
    -f pipeline/docs_fmt.awk -f /dev/fd/3 "$2" 3<<'AWK'
function fmt(t) { return t < 0.001 ? "%.5f" : t < 0.01 ? "%.4f" : "%.3f" }   # digits by the bar
function shift(x, t,    s) {
    if (x == "nan") return "—"
    s = sprintf(fmt(t), x < 0 ? -x : x)
    return s ~ /^[0.]*$/ ? "0" : minus((x < 0 ? "-" : "+") s)
}
/^#/ { next }
!h {
    for (i = 1; i <= NF; i++) c[$i] = i; h = 1
    need("headline knob setting reference t measured mu p_target n_pairs effect effect_se bound below_bar cpu_ratio cpu_h k_needed k_needed_third")
    if (kind == "knobs") {
        print "| headline (t) | knob | setting (against) | at μ, p | shift | CPU × | verdict |"
        print "|---|---|---|---|---|---|---|"
    } else {
        print "| headline | t | e at K | K for e ≤ t | K for e ≤ t/3 (CPU-h) | shift, all p | shift, p ≤ 5·10⁻⁴ |"
        print "|---|---|---|---|---|---|---|"
    }
    next
}
kind == "knobs" && v("knob") != "realizations" && v("knob") != "fit_range" && v("measured") == 1 {
    label = v("headline") == last ? "" : v("headline") " (" v("t") ")"; last = v("headline")
    b = v("below_bar")
    verdict = b == 1 ? "below t" : b == 0 ? "above t" : sprintf("< %.2g, undecided", v("bound"))
    printf "| %s | %s | %s (%s) | %s, %s | %s | %.2f | %s |\n", label, v("knob"), v("setting"),
        v("reference"), num(v("mu")), num(v("p_target")), dpm(v("effect"), v("effect_se"), fmt(v("t"))),
        v("cpu_ratio"), verdict
}
kind == "stat" && v("knob") == "realizations" {
    name = v("headline"); t[name] = v("t"); K[name] = v("setting"); e[name] = v("effect_se")
    kn[name] = v("k_needed"); k3[name] = v("k_needed_third"); cpuK[name] = v("cpu_h"); order[++n] = name
}
kind == "stat" && v("knob") == "fit_range" { fr[v("headline"), v("setting")] = v("effect") }
END {
    if (bad) exit 3
    for (i = 1; i <= n; i++) {
        s = order[i]; per = cpuK[s] / K[s]
        printf "| %s | %s | %s at %d | %s | %s (%.0f) | %s | %s |\n", s, t[s], e[s] == "nan" ? "—" : sprintf("%.2g", e[s]), K[s],
            kn[s] == "nan" ? "—" : kn[s], k3[s] == "nan" ? "—" : k3[s], k3[s] == "nan" ? 0 : k3[s] * per,
            shift(fr[s, "all"], t[s]), shift(fr[s, "p5e-4"], t[s])
    }
}
AWK
