#!/usr/bin/env bash
# marginal_size.sh OUT SCENE_DIR... — the size series of the marginal-line
# study (pipeline/marginal.mk, `make marginal-size`): one row per packing of
# each scene's realizations.tsv (FORMATS.md section 4), the columns the
# question "is the cone lost in a few packings at once, or in all a little?"
# needs: scene, N, mu, p_target, realization, converged, z, n_m under the
# counted rule (m >= 1 - 1e-6) and by the jump of C(m), and d = z - 3 - n_m
# under each.  The scenes' rows in the order given, each scene's in its
# table's order.  The input of figures/marginal_size.gp (the histograms of
# n_m per realization) and of marginal_docs.sh spread.
# Exit: 0 ok, 2 usage, 3 bad input (names the table); nothing is written on error.
set -eu -o pipefail
[ $# -ge 2 ] || { echo "usage: $0 OUT SCENE_DIR..." >&2; exit 2; }
out=$1; shift
die() { echo "marginal_size.sh: $*" >&2; rm -f "$out.tmp"; exit 3; }
{
    echo "# tool: marginal_size.sh"
    for d in "$@"; do echo "# inputs: $(basename "$d")/realizations.tsv"; done
    echo "# col scene: -, the study scene"
    echo "# col N: 1, grains"
    echo "# col mu: 1, friction coefficient"
    echo "# col p_target: 1, target pressure"
    echo "# col realization: 1, realization number"
    echo "# col converged: 1, 1 if the packing met its stopping rule"
    echo "# col z: 1, contact number of the rattler-free network"
    echo "# col n_m_e1e-6: 1, fully mobilised contacts per grain, m >= 1 - 1e-6 (the counted rule)"
    echo "# col n_m_jump: 1, the same from the jump of C(m) at m = 1 (jump_fit.c)"
    echo "# col d_e1e-6: 1, z - 3 - n_m_e1e-6"
    echo "# col d_jump: 1, z - 3 - n_m_jump"
    printf 'scene\tN\tmu\tp_target\trealization\tconverged\tz\tn_m_e1e-6\tn_m_jump\td_e1e-6\td_jump\n'
} > "$out.tmp"
for d in "$@"; do
    t=$d/realizations.tsv
    [ -f "$t" ] || die "$t: no such table"
    grep -v '^#' "$t" | awk -F'\t' -v OFS='\t' -v scene="$(basename "$d")" -v t="$t" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
                  split("N mu p_target realization converged z n_m_e1e-6 n_m_jump", need, " ")
                  for (k in need) if (!(need[k] in c)) { print t ": no column " need[k] > "/dev/stderr"; bad = 1; exit 3 }
                  next }
        { z = $c["z"]; a = $c["n_m_e1e-6"]; j = $c["n_m_jump"]
          print scene, $c["N"], $c["mu"], $c["p_target"], $c["realization"], $c["converged"], z, a, j,
                (z == "nan" || a == "nan") ? "nan" : sprintf("%.10g", z - 3 - a),
                (z == "nan" || j == "nan") ? "nan" : sprintf("%.10g", z - 3 - j) }
        END { if (NR < 2 && !bad) { print t ": no rows" > "/dev/stderr"; exit 3 } }' >> "$out.tmp" \
        || die "$t: unreadable (above)"
done
mv "$out.tmp" "$out"
