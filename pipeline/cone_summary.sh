#!/usr/bin/env bash
# cone_summary.sh OUT [--events LOG] TRACE.tsv... — how the contacts on the Coulomb cone are
# lost during a run (jam_simulate --cone-trace; pipeline/marginal.mk,
# `make marginal-cone`): per trace, for each damping stage of the run, the
# contacts on the cone (m >= 1 - 1e-6) when the stage starts and when it
# ends, the largest loss between two lines of the trace (one trace interval)
# and the share of the stage's loss that the 5 largest such losses make: a
# loss made of a few global events has a share near 1, a steady one near 0;
# the most contacts on the cone at one line (a rise above the start: many
# contacts sliding at once) and the contacts at the stage's start and end.
# With --events, the event log of the traced runs (pipeline/run_step.sh):
# the code version of each trace's run (its packing, the trace's name with
# .h5) as a "# code_version:" line (a trace carries none itself).
# Exit: 0 ok, 2 usage, 3 bad input (names the trace); nothing written on error.
set -eu -o pipefail
usage() { echo "usage: $0 OUT [--events LOG] TRACE.tsv..." >&2; exit 2; }
[ $# -ge 2 ] || usage
out=$1; shift
events=
if [ "$1" = --events ]; then [ $# -ge 3 ] || usage; events=$2; shift 2; fi
die() { echo "cone_summary.sh: $*" >&2; rm -f "$out.tmp"; exit 3; }
[ -z "$events" ] || [ -r "$events" ] || die "$events: cannot read"
{
    echo "# tool: cone_summary.sh"
    for t in "$@"; do echo "# inputs: $(basename "$t")"; done
    { grep -h '^# code_version: ' "$@" 2>/dev/null || true; } | sort -u   # the inputs' code versions (a missing input: below)
    if [ -n "$events" ]; then   # each run's, from its simulator's start event
        for t in "$@"; do
            grep -F "\"target\":\"${t%.cone.tsv}.h5\"" "$events" | sed -n 's/.*"code_version":"\([^"]*\)".*/# code_version: \1/p' || true
        done | sort -u
    fi
    echo "# col trace: -, the trace (its file name without .cone.tsv)"
    echo "# col stage: 1, damping stage (0 forming, 1 quench, 2 settle, 3 no drag)"
    echo "# col steps: steps, trace lines of the stage times the trace interval"
    echo "# col on_start, on_end: 1, contacts on the cone at the stage's first and last line"
    echo "# col near_end: 1, contacts with m >= 0.99 at the stage's last line"
    echo "# col max_loss: 1, the largest drop of on_cone between consecutive lines"
    echo "# col top5_share: 1, the 5 largest drops over the sum of all drops (nan: none)"
    echo "# col on_max: 1, the most contacts on the cone at one line of the stage (a rise: contacts sliding)"
    echo "# col contacts_start, contacts_end: 1, contacts at the stage's first and last line (a change: rearrangement)"
    printf 'trace\tstage\tsteps\ton_start\ton_end\tnear_end\tmax_loss\ttop5_share\ton_max\tcontacts_start\tcontacts_end\n'
} > "$out.tmp"
for t in "$@"; do
    [ -r "$t" ] || die "$t: cannot read"
    name=$(basename "$t" .cone.tsv)
    grep -v '^#' "$t" | awk -F'\t' -v name="$name" -v t="$t" '
        function flush(   n, i, j, tmp, top) {
            if (!started) return
            n = nd; for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (dr[j] > dr[i]) { tmp = dr[i]; dr[i] = dr[j]; dr[j] = tmp }
            top = 0; for (i = 1; i <= 5 && i <= n; i++) top += dr[i]
            printf "%s\t%d\t%d\t%d\t%d\t%d\t%d\t%s\t%d\t%d\t%d\n", name, stage, last_step - first_step, on0, on_prev, near_prev,
                   (n ? dr[1] : 0), (sum > 0 ? sprintf("%.4f", top / sum) : "nan"), on_max, contacts0, contacts_prev
            delete dr; nd = 0; sum = 0 }
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
                  if (!("step" in c) || !("stage" in c) || !("on_cone" in c) || !("near_cone" in c) || !("contacts" in c)) { bad = 1; exit }
                  next }
        { if (!started || $c["stage"] != stage) { flush(); started = 1; stage = $c["stage"]; on0 = $c["on_cone"]; first_step = $c["step"]
                                                  on_max = $c["on_cone"]; contacts0 = $c["contacts"] }
          else if ($c["on_cone"] < on_prev) { dr[++nd] = on_prev - $c["on_cone"]; sum += dr[nd] }
          if ($c["on_cone"] > on_max) on_max = $c["on_cone"]
          on_prev = $c["on_cone"]; near_prev = $c["near_cone"]; contacts_prev = $c["contacts"]; last_step = $c["step"] }
        END { if (bad) exit 3; if (!started) exit 4; flush() }' >> "$out.tmp" \
        || die "$t: not a cone trace (no step, stage, contacts, on_cone, near_cone columns, or no lines)"
done
mv "$out.tmp" "$out"
