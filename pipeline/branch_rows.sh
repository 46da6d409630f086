#!/usr/bin/env bash
# branch_rows.sh CONTENT_TOOL OUT PATH... — one row per packing of a scene
# for the drag-off branches study (pipeline/branches.mk): the radius scale
# the inflation ended at (the packing's parameter rs_final: the grains'
# radii over those it was seeded with) and its statistics from
# the rNN.stats.tsv beside it (z, φ₊R, φ₋R, rattler fraction).  PATH:
# points/mu_<mu>/p_<p>/rNN.h5 relative to OUT.  A "# code_version:" line
# per code version the packings name.
# Exit: 0 ok, 2 usage, 3 a packing or its statistics missing or unreadable
# (named; nothing is printed then).
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: branch_rows.sh CONTENT_TOOL OUT PATH..." >&2; exit 2; }
tool=$1 out=$2
shift 2
rows= versions=
for rel in "$@"; do
    stats=$out/${rel%.h5}.stats.tsv
    rs=$("$tool" --meta rs_final "$out/$rel" 2>/dev/null) \
        || { echo "branch_rows.sh: $out/$rel: no packing with rs_final" >&2; exit 3; }
    versions+=$("$tool" --meta code_version "$out/$rel")$'\n'
    [ -r "$stats" ] || { echo "branch_rows.sh: $stats: cannot read" >&2; exit 3; }
    row=$(awk -F'\t' -v stats="$stats" '
        /^#/ { next }
        !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
             split("mu p_target realization z phi_pR phi_mR rattler_fraction", k, " ")
             for (i in k) if (!(k[i] in c)) { print "branch_rows.sh: " stats ": no column " k[i] > "/dev/stderr"; exit 3 }
             next }
        { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s", $c["mu"], $c["p_target"], $c["realization"],
                 $c["z"], $c["phi_pR"], $c["phi_mR"], $c["rattler_fraction"]; n++ }
        END { if (h && n != 1) { print "branch_rows.sh: " stats ": not one data row" > "/dev/stderr"; exit 3 } }' "$stats")
    [ -n "$row" ] || { echo "branch_rows.sh: $stats: no data row" >&2; exit 3; }
    rows+=$(printf '%s\t%s\t%s' "$row" "$rs" "$rel")$'\n'
done
echo "# tool: branch_rows.sh (the drag-off branches study, pipeline/branches.mk)"
printf '%s' "$versions" | sort -u | sed 's/^/# code_version: /'
echo "# rs_final: the radius scale the inflation ended at (grain radii over their seeded values)"
printf 'mu\tp_target\trealization\tz\tphi_pR\tphi_mR\trattler_fraction\trs_final\tpath\n'
printf '%s' "$rows" | sort -t$'\t' -k1,1g -k2,2g -k3,3n
