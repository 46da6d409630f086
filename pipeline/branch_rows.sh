#!/usr/bin/env bash
# branch_rows.sh CONTENT_TOOL OUT EVENTS PATH... — one row per packing of a scene
# for the drag-off branches study (pipeline/branches.mk): the radius scale
# the inflation ended at (the packing's parameter rs_final: the grains'
# radii over those it was seeded with) and its statistics from
# the rNN.stats.tsv beside it (z, φ₊R, φ₋R, rattler fraction).  PATH:
# points/mu_<mu>/p_<p>/rNN.h5 relative to OUT (or @LIST, pipeline/path_list.sh).  A "# code_version:" line
# per code version the packings name.  From the event log EVENTS (the
# run's events.jsonl, '-' for none), the contact number of all grains
# (z_all, rattlers included) at the last checkpoint with the drag on
# (stage 1), its lowest at a checkpoint with the drag off (stage 3), and
# the checkpoints with the drag off (one per 200000 steps by default):
# nan / 0 where the log holds none (a short stage, a packing of another
# sitting).  A packing's latest fresh run counts (a resumed one continues it).
# Exit: 0 ok, 2 usage, 3 a packing or its statistics missing or unreadable
# (named; nothing is printed then).
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: branch_rows.sh CONTENT_TOOL OUT EVENTS PATH..." >&2; exit 2; }
tool=$1 out=$2 events=$3
shift 3
. "$(dirname "$0")/path_list.sh"
expand_path_list "$@"
[ "$events" = - ] || [ -r "$events" ] || { echo "branch_rows.sh: $events: cannot read" >&2; exit 3; }
# per packing (its path from points/ on): z_all last in stage 1, lowest in stage 3, stage-3 checkpoints
stages=$( [ "$events" = - ] || grep -F '"tool":"jam_simulate"' "$events" | awk '
    function field(name,    v) { if (!match($0, "\"" name "\":[^,}]*")) return ""
        v = substr($0, RSTART + length(name) + 3, RLENGTH - length(name) - 3); gsub(/"/, "", v); return v }
    { t = field("target"); if (!sub(/.*\/points\//, "points/", t)) next; e = field("event")
      if (e == "start" && field("resumed_at_step") == "-1") { z1[t] = "nan"; z3[t] = "nan"; n3[t] = 0 }
      else if (e == "checkpoint") {
          if (field("stage") == 1) z1[t] = field("z_all")
          else if (field("stage") == 3) { z = field("z_all") + 0; if (!n3[t]++ || z < z3[t]) z3[t] = z } } }
    END { for (t in z1) printf "%s\t%s\t%s\t%d\n", t, z1[t], z3[t], n3[t] }')
rows= versions=
for rel in "${paths[@]}"; do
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
echo "# z_all_drag_on, z_all_min_drag_off, checkpoints_drag_off: from ${events##*/} (see branch_rows.sh)"
printf 'mu\tp_target\trealization\tz\tphi_pR\tphi_mR\trattler_fraction\trs_final\tz_all_drag_on\tz_all_min_drag_off\tcheckpoints_drag_off\tpath\n'
# the event columns joined in one pass (the log's summary read first, then the rows)
{ printf '%s\n' "$stages"; echo '--'; printf '%s' "$rows"; } | awk -F'\t' -v OFS='\t' '
    $0 == "--" { rows = 1; next }
    !rows { if (NF == 4) ev[$1] = $2 OFS $3 OFS $4; next }
    { rel = $NF; $NF = ((rel in ev) ? ev[rel] : "nan" OFS "nan" OFS "0") OFS rel; print }' |
    sort -t$'\t' -k1,1g -k2,2g -k3,3n
