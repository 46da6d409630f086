#!/usr/bin/env bash
# scene_cost_docs.sh COST.tsv... — what runs cost, as a docs table (a
# renderer of `make docs`, pipeline/render_docs.sh): one row per
# jam_plan --actual table (a published results/<run>/cost.tsv), named by its
# folder, with its scene, the packings finished, their CPU (mean per packing
# too) and the wall time that is on two free cores (the packings are
# independent, so CPU / 2), and measured / predicted: their CPU over what the
# plan's model, fitted to the logs it read, predicted for them.  A part of a
# run also gives the whole at that ratio, as cost.txt does.
# Exit: 0 ok, 2 usage, 3 a table without the head lines of jam_plan --actual.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: scene_cost_docs.sh COST.tsv..." >&2; exit 2; }
for f in "$@"; do [ -r "$f" ] || { echo "scene_cost_docs.sh: $f: cannot read" >&2; exit 3; }; done
awk -F'\t' -f "$(dirname "$0")/docs_fmt.awk" -f /dev/fd/3 "$@" 3<<'AWK'
function die(m) { print "scene_cost_docs.sh: " m > "/dev/stderr"; bad = 1; exit 3 }
function hours(s) { return sprintf(s < 36000 ? "%.2f h" : "%.1f h", s / 3600) }
function row(    run, whole) {
    if (!cost_head_ok()) die(prev ": no # scene:, # done:, # cpu_done_s:, # pred_done_s: or # pred_total_s: line (jam_plan --actual)")
    if (cost_done + 0 < 1 || cost_pred_done + 0 <= 0) die(prev ": no packing finished")
    run = prev; sub(/\/[^\/]*$/, "", run); sub(/^.*\//, "", run)
    whole = cost_pred_total * cost_cpu / cost_pred_done
    rows = rows sprintf("| `%s` | `%s` | %s | %s%s | %.1f s | %s | %.3f |\n", run, cost_scene,
        cost_done == cost_total ? cost_total : cost_done " of " cost_total, hours(cost_cpu),
        cost_done == cost_total ? "" : " (all at that ratio: " hours(whole) ")",
        cost_cpu / cost_done, hours(cost_cpu / 2), cost_cpu / cost_pred_done)
}
FNR == 1 && NR > 1 { row(); cost_head_reset() }
{ prev = FILENAME; cost_head() }
END {
    if (bad) exit 3
    row()
    print "| run | scene | packings | CPU | per packing | on two cores | measured / predicted |"
    print "|---|---|---|---|---|---|---|"
    printf "%s", rows
}
AWK
