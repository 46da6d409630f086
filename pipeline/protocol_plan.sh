#!/usr/bin/env bash
# protocol_plan.sh — the predicted CPU of the protocol study (`make protocol-plan`,
# pipeline/protocol.mk), before it runs.
#
# usage: pipeline/protocol_plan.sh -b BIN -d DATA -s SCENE_DIR -r REF [-j JOBS]
#                                  [-e LOG]... -- SCENE...
#   Every SCENE (SCENE_DIR/SCENE.scene) through jam_plan (BIN/jam_plan, its
#   steps model in mu, p and N), over the finished packings of the event logs
#   DATA/*/events.jsonl and the -e LOGs — of the default protocol only: a
#   packing of a scene whose omega0 or drag differs from REF's is left out of
#   the model (jam_plan would take it for a default one at the same mu, p, N).
#   Such a variant scene's prediction is then scaled by its cost ratio to REF,
#   measured on the packings that both have run (same mu, p, realization, N:
#   the same start): sum of the variant's CPU over sum of REF's.  Without a
#   pair the ratio is unknown (1 is used, and said: run make protocol-calibrate).
#   Total: the sum; its error the sum of the scenes' errors (their model
#   coefficients are shared, so they add coherently).
# Exit: 0 ok, 2 usage, 3 bad input (a scene file, jam_plan's own error).
set -eu -o pipefail
usage() { echo "usage: $0 -b BIN -d DATA -s SCENE_DIR -r REF [-j JOBS] [-e LOG]... -- SCENE..." >&2; exit 2; }
bin= data= sdir= ref= jobs=1 logs=()
while getopts "b:d:s:r:j:e:h" opt; do
    case $opt in
        b) bin=$OPTARG ;; d) data=$OPTARG ;; s) sdir=$OPTARG ;; r) ref=$OPTARG ;;
        j) jobs=$OPTARG ;; e) logs+=("$OPTARG") ;; *) usage ;;
    esac
done
shift $((OPTIND - 1))
[ -n "$bin" ] && [ -n "$data" ] && [ -n "$sdir" ] && [ -n "$ref" ] && [ $# -gt 0 ] || usage
die() { echo "protocol_plan.sh: $*" >&2; exit 3; }
for f in "$data"/*/events.jsonl; do [ -f "$f" ] && logs+=("$f"); done
[ ${#logs[@]} -gt 0 ] || die "no event log under $data and none given (-e): run a scene first (make SCENE=tiny tables is enough for a rough plan)"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the protocol of a scene: its omega0 and drags (the physics lines of any point)
protocol() {
    local f=$sdir/$1.scene
    [ -f "$f" ] || die "$f: no scene file"
    local grid mu p
    grid=$("$bin/jam_scene" grid "$f") || die "$f: jam_scene cannot read it"
    mu=$(sed -n 's/^SCENE_MUS := \([^ ]*\).*/\1/p' <<< "$grid"); p=$(sed -n 's/^SCENE_PS := \([^ ]*\).*/\1/p' <<< "$grid")
    "$bin/jam_scene" stamp "$f" "$mu" "$p" | grep -E '^(omega0|damp_initial|damp_final|damp_switch_ke) ' | tr '\n' ' ' \
        || die "$f: jam_scene cannot read it"
}
ref_protocol=$(protocol "$ref")
variants=()
for s in "$@"; do [ "$(protocol "$s")" = "$ref_protocol" ] || variants+=("$s"); done

# The simulator's last finish event of each packing of the logs: the
# default-protocol ones into default.jsonl (jam_plan's model), and each
# variant's cost ratio to REF, "V RATIO PAIRS" (jam_plan --packings, which
# reads the logs through src/studies/protocol_plan.h).
args=(--packings "$tmp/default.jsonl" --reference "$ref")
for l in "${logs[@]}"; do args+=(--events "$l"); done
for v in "${variants[@]}"; do args+=(--variant "$v"); done
"$bin/jam_plan" "${args[@]}" > "$tmp/ratios.txt" || die "jam_plan --packings on the logs failed (above)"
[ -s "$tmp/default.jsonl" ] || die "no finished default-protocol packing in the logs (${logs[*]})"

printf '%-22s %8s %12s %8s %12s  %s\n' scene packings jam_plan_cpu ratio predicted "(ratio from)"
total=0 sd=0 longest=0
for s in "$@"; do
    "$bin/jam_plan" --scene "$sdir/$s.scene" --events "$tmp/default.jsonl" -j "$jobs" --tsv "$tmp/$s.tsv" \
        > "$tmp/$s.out" || die "jam_plan on $sdir/$s.scene failed (above)"
    cpu=$(sed -n 's/^# cpu_total_s: //p' "$tmp/$s.tsv"); csd=$(sed -n 's/^# cpu_sd_s: //p' "$tmp/$s.tsv")
    npk=$(sed -n 's/^plan for .* = \([0-9]*\) packings$/\1/p' "$tmp/$s.out")
    ratio=1 from="default protocol"
    if [[ " ${variants[*]:-} " == *" $s "* ]]; then
        read -r ratio pairs < <(awk -v v="$s" '$1 == v { print $2, $3 }' "$tmp/ratios.txt")
        if [ "$ratio" = nan ]; then ratio=1 from="none: run make protocol-calibrate"; else from="$pairs pairs"; fi
    fi
    pred=$(awk -v c="$cpu" -v r="$ratio" 'BEGIN { printf "%.0f", c * r }')
    printf '%-22s %8s %10.0f s %8s %10s s  (%s)\n' "$s" "$npk" "$cpu" "$ratio" "$pred" "$from"
    read -r total sd < <(awk -v t="$total" -v d="$sd" -v c="$cpu" -v e="$csd" -v r="$ratio" \
        'BEGIN { printf "%.6g %.6g\n", t + c * r, d + e * r }')
done
grep -h '^note:\|^ns per' "$tmp"/*.out | sort -u || true
awk -v t="$total" -v d="$sd" -v j="$jobs" 'BEGIN {
    printf "protocol study: CPU %.2f h +- %.2f h (%.0f s); wall about %.2f h at -j%d\n", t / 3600, d / 3600, t, t / j / 3600, j }'
