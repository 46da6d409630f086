#!/usr/bin/env bash
# first_hour_docs.sh COST.tsv FIRST_HOUR.tsv — what the first `make figures`
# costs, as the README's paragraph (a renderer of `make docs`,
# pipeline/render_docs.sh), the one place that number is stated:
#   COST.tsv        jam_plan --actual of a run (results/default/cost.tsv,
#                   pipeline/results.mk): its '# scene:', '# done: K of M
#                   packings', '# cpu_done_s:', '# pred_done_s:' and
#                   '# pred_total_s:' lines.  A whole run (K = M): its CPU.
#                   A part of one: the plan's total at the measured ratio,
#                   cpu_done_s / pred_done_s (as cost.txt says), and K of M
#                   named
#   FIRST_HOUR.tsv  pipeline/first_hour.sh: the Debian packages, their
#                   download and installed size, the disk of the build and
#                   the scene's data
# The wall time is the CPU time over the two jobs of `make -j2` (the
# packings are independent; the pipeline's other steps take seconds).
# Exit: 0 ok, 2 usage, 3 a line or item missing.
set -euo pipefail
[ $# -eq 2 ] && [ -r "$1" ] && [ -r "$2" ] || { echo "usage: first_hour_docs.sh COST.tsv FIRST_HOUR.tsv" >&2; exit 2; }
awk -F'\t' -v cost="$1" -v fh="$2" -f "$(dirname "$0")/docs_fmt.awk" -f /dev/fd/3 "$1" "$2" 3<<'AWK'
function die(m) { print "first_hour_docs.sh: " m > "/dev/stderr"; bad = 1; exit 3 }
FILENAME == cost { cost_head() }
FILENAME == fh && !/^#/ { if (!h) { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }; item[$c["item"]] = $c["value"] }
END {
    if (bad) exit 3
    if (!cost_head_ok())
        die(cost ": no # scene:, # done:, # cpu_done_s:, # pred_done_s: or # pred_total_s: line (jam_plan --actual)")
    if (cost_done + 0 < 1 || cost_pred_done + 0 <= 0) die(cost ": no packing finished")
    whole = (cost_done == cost_total) ? cost_cpu : cost_pred_total * cost_cpu / cost_pred_done
    how = (cost_done == cost_total) ? "" : sprintf(" (%d measured, the rest from `make plan`)", cost_done)
    split("debian_packages download_mb installed_mb build_mb data_mb", want, " ")
    for (i = 1; i <= 5; i++) if (!(want[i] in item)) die(fh ": no item " want[i])
    printf "First run: `install-deps.sh` installs what is missing (`sudo` if not root): on a\n"
    printf "minimal Debian 12, %d packages (%d MB download, %d MB installed).  Then\n", item["debian_packages"], item["download_mb"], item["installed_mb"]
    printf "`make -j2 figures` makes the %s scene, %d packings%s: %.1f CPU-min,\n", cost_scene, cost_total, how, whole / 60
    printf "about %.0f min on two free cores, %d MB of disk (from `%s`, `%s`).\n", whole / 120, item["build_mb"] + item["data_mb"], cost, fh
}
AWK
