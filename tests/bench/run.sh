#!/bin/bash
# tests/bench/run.sh — cost benchmarks of the simulator, with LAMMPS side by side.
#
#   BUILD=build bash tests/bench/run.sh            # full: 4-5 minutes CPU (idle machine)
#   BUILD=build QUICK=1 bash tests/bench/run.sh    # smoke test: about 40 s
# Also: REPEATS, PSTEPS, SIZES="256 1000", MUS="0.1", CONV_POINTS="0.1:2e-5" ("" skips
# that part), BENCH_CPU, BENCH_DATA, BENCH_RESULTS (the table's copy, default
# $BUILD/bench/results.txt).
#
# 1. ns per particle-step at N = 256, 1000, 4000, mu = 0 and 0.1, from the jammed
#    states in tests/bench/states (BENCH_DATA to use others; README.md there),
#    with the physics of the LAMMPS deck in.hm2d.lmp (bench.scene: Hertz-Mindlin,
#    contact dashpots, no global drag; LAMMPS at our dt).  Ours and LAMMPS alternate,
#    each pinned to one core (taskset -c BENCH_CPU, default the last CPU) with
#    OMP_NUM_THREADS=1; medians of REPEATS runs (default 5, QUICK 1), each run
#    PSTEPS particle-steps (2e7, QUICK 2e6; steps = PSTEPS / N).
#    Ours: CPU seconds of the run minus those of an --evaluate run (read,
#    list build, one evaluation, write), per particle-step.  LAMMPS: its
#    "Loop time" (setup excluded) times its reported "% CPU use", i.e. the
#    CPU seconds of the loop, per particle-step (CPU, not wall, on both sides:
#    a busy machine inflates wall times).  LAMMPS models:
#    mu = 0.1 'granular' (pair granular hertz/material + mindlin history);
#    mu = 0 'nofric' (hertz/material + linear_nohistory): each code's
#    frictionless path.
# 2. Steps and CPU seconds to converge from a random start at N = 1000 for
#    (mu, p) = (1e-3, 5e-6), (0.1, 2e-5), (10, 2e-5), realization 0, scene
#    tests/bench/converge.scene (default physics; QUICK caps the runs at
#    200000 steps, so they report "no").
#
# The table goes to stdout and to $BENCH_RESULTS.  No LAMMPS (lmp not
# on PATH): the header says so and how to install it, and the table has no
# LAMMPS columns and no ratio.  Exit 1 if a run of ours fails.
set -eu -o pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
BUILD=${BUILD:-build}
case "$BUILD" in /*) ;; *) BUILD=$ROOT/$BUILD ;; esac
QUICK=${QUICK:-0}
SIM=$BUILD/bin/jam_simulate
DATA=${BENCH_DATA:-$HERE/states}
CPU=${BENCH_CPU:-$(($(nproc) - 1))}
if [ "$QUICK" = 1 ]; then
    REPEATS=${REPEATS:-1}; PSTEPS=${PSTEPS:-2000000}; CONV_CAP=200000
else
    REPEATS=${REPEATS:-5}; PSTEPS=${PSTEPS:-20000000}; CONV_CAP=
fi
SIZES=${SIZES-256 1000 4000}
MUS=${MUS-0 0.1}
CONV_POINTS=${CONV_POINTS-1e-3:5e-6 0.1:2e-5 10:2e-5}

[ -x "$SIM" ] || { echo "run.sh: $SIM not built (make tools)" >&2; exit 1; }
for N in $SIZES; do
    [ -r "$DATA/conf_N$N.txt" ] || { echo "run.sh: no $DATA/conf_N$N.txt (set BENCH_DATA)" >&2; exit 1; }
done
LMP=$(command -v lmp || true)
export OMP_NUM_THREADS=1
PIN=(taskset -c "$CPU")
command -v taskset > /dev/null || PIN=()
RESULTS=${BENCH_RESULTS:-$BUILD/bench/results.txt}
mkdir -p "$(dirname "$RESULTS")"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/jam_bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# LAMMPS reads its own data format: made from the same text files, in scratch
if [ -n "$LMP" ]; then
    for N in $SIZES; do
        bash "$HERE/conf_to_lmp.sh" "$DATA/conf_N$N.txt" "$DATA/conf_N$N.vel" > "$tmp/conf_N$N.lmp"
    done
fi
res=$tmp/results.txt

median() { sort -g | awk '{a[NR] = $1} END {if (NR == 0) print "nan"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# cpu_s of the last "finish" event in an event log
cpu_of() { sed -n 's/.*"event":"finish".*"cpu_s":\([0-9.eE+-]*\).*/\1/p' "$1" | tail -n 1; }
field_of() { sed -n "s/.*\"event\":\"finish\".*\"$2\":\([0-9.eE+-]*\).*/\1/p" "$1" | tail -n 1; }
attr_of() {   # /parameters attribute of a packing file
    if command -v h5dump > /dev/null; then
        h5dump -a "/parameters/$2" "$1" 2> /dev/null | sed -n 's/.*(0): "\(.*\)".*/\1/p'
    else
        echo "?"
    fi
}
ours() {   # ours N MU STEPS|evaluate -> cpu seconds
    local N=$1 mu=$2 what=$3 log=$tmp/ev.$$.log
    rm -f "$log"
    local mode=(--steps "$what")
    [ "$what" = evaluate ] && mode=(--evaluate)
    local rc=0
    "${PIN[@]}" "$SIM" --scene "$HERE/bench.scene" --from "$DATA/conf_N$N.txt" \
        --vel "$DATA/conf_N$N.vel" --mu "$mu" "${mode[@]}" -o "$tmp/ours.h5" \
        --event-log "$log" --quiet > "$tmp/ours.out" 2>&1 || rc=$?
    # --steps runs are written as "not converged" (exit 6): that is expected
    if [ "$rc" != 0 ] && [ "$rc" != 6 ]; then
        echo "run.sh: jam_simulate failed (exit $rc):" >&2
        cat "$tmp/ours.out" >&2
        return 1
    fi
    cpu_of "$log"
}
lammps() {   # lammps N MU STEPS DT -> loop CPU seconds
    local N=$1 mu=$2 steps=$3 dt=$4 model=granular
    [ "$mu" = 0 ] && model=nofric
    (cd "$tmp" && "${PIN[@]}" "$LMP" -in "$HERE/in.hm2d.lmp" -var data "$tmp/conf_N$N.lmp" \
        -var model "$model" -var mu "$mu" -var steps "$steps" -var thermo "$steps" -var dt "$dt" \
        -log none -echo none > "$tmp/lmp.out" 2>&1) || { echo "run.sh: lmp failed" >&2; tail -5 "$tmp/lmp.out" >&2; echo nan; return 0; }
    # CPU seconds of the loop: its wall time times the CPU use LAMMPS reports
    # (on a busy machine the wall time counts other processes' time too)
    awk '/^Loop time of/ {t = $4} /% CPU use/ {c = $1; sub("%", "", c)} END {print t * c / 100}' "$tmp/lmp.out"
}

{
    echo "# jam bench  $(date -u +%Y-%m-%dT%H:%M:%SZ)  host $(hostname)  cpu $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
    echo "# code $(cat "$BUILD/code_version.txt" 2> /dev/null || echo '?')  lammps: ${LMP:-none (WITH_LAMMPS=1 bash pipeline/install-deps.sh installs it)}  pinned to cpu $CPU  repeats $REPEATS  particle-steps per run $PSTEPS$([ "$QUICK" = 1 ] && echo "  QUICK=1")"
    echo "# 1. cost from the jammed state (bench.scene: Hertz-Mindlin + dashpots, no drag); ns per particle-step, medians"
    printf '# %s\t%s\t%s\t%s\t%s' N mu steps dt_ours ours_ns
    if [ -n "$LMP" ]; then printf '\t%s\t%s\n' lammps_ns lammps/ours; else printf '\n'; fi
} | tee "$res"

for N in $SIZES; do
    steps=$((PSTEPS / N))
    for mu in $MUS; do
        : > "$tmp/o"; : > "$tmp/l"; : > "$tmp/e"
        # LAMMPS runs at our time step (the simulator chooses it from the
        # stiffest contact, 0.18 at mu = 0.1 and 0.33 at mu = 0 for N = 256):
        # both codes integrate the same dynamics.
        for r in $(seq 1 "$REPEATS"); do
            ours "$N" "$mu" evaluate >> "$tmp/e"
            ours "$N" "$mu" "$steps" >> "$tmp/o"
            dt=$(attr_of "$tmp/ours.h5" dt_final)
            [ -n "$LMP" ] && lammps "$N" "$mu" "$steps" "$dt" >> "$tmp/l"
        done
        e=$(median < "$tmp/e"); o=$(median < "$tmp/o")
        ons=$(awk -v o="$o" -v e="$e" -v n="$N" -v s="$steps" 'BEGIN {printf "%.1f", 1e9 * (o - e) / (n * s)}')
        if [ -n "$LMP" ]; then
            l=$(median < "$tmp/l")
            lns=$(awk -v l="$l" -v n="$N" -v s="$steps" 'BEGIN {printf "%.1f", 1e9 * l / (n * s)}')
            ratio=$(awk -v a="$lns" -v b="$ons" 'BEGIN {printf "%.2f", (b > 0 ? a / b : 0)}')
            printf '%s\t%s\t%s\t%.4g\t%s\t%s\t%s\n' "$N" "$mu" "$steps" "$dt" "$ons" "$lns" "$ratio"
        else
            printf '%s\t%s\t%s\t%.4g\t%s\n' "$N" "$mu" "$steps" "$dt" "$ons"
        fi | tee -a "$res"
    done
done

{
    echo "# 2. converge from a random start, N = 1000 (converge.scene${CONV_CAP:+, capped at $CONV_CAP steps})"
    printf '# %s\t%s\t%s\t%s\t%s\t%s\n' mu p steps cpu_s ns_per_particle_step converged
} | tee -a "$res"
scene=$HERE/converge.scene
if [ -n "$CONV_CAP" ]; then
    scene=$tmp/converge.scene
    sed "s/^max_steps.*/max_steps = $CONV_CAP/" "$HERE/converge.scene" > "$scene"
fi
for pt in $CONV_POINTS; do
    mu=${pt%%:*}; p=${pt#*:}; log=$tmp/conv.log
    rm -f "$log"
    rc=0
    "${PIN[@]}" "$SIM" --scene "$scene" --mu "$mu" --p "$p" -r 0 -o "$tmp/conv.h5" \
        --event-log "$log" --quiet > "$tmp/conv.out" 2>&1 || rc=$?
    if [ "$rc" != 0 ] && [ "$rc" != 6 ]; then
        echo "run.sh: jam_simulate failed (exit $rc):" >&2
        cat "$tmp/conv.out" >&2
        exit 1
    fi
    conv=no; [ "$rc" = 0 ] && conv=yes
    printf '%s\t%s\t%s\t%.2f\t%.1f\t%s\n' "$mu" "$p" "$(field_of "$log" steps)" "$(cpu_of "$log")" \
        "$(field_of "$log" ns_per_particle_step)" "$conv" | tee -a "$res"
done
cp "$res" "$RESULTS"
echo "# written to $RESULTS"
