#!/usr/bin/env bash
# analysis_same_bytes.sh — the analysis tools of two builds give the same
# bytes on the same data: run the analysis chain of pipeline/scene.mk
# (jam_aggregate, jam_extrapolate with every range variant, jam_muscale,
# jam_verify with --alt and --tsv) and the event-log tools (jam_log summary
# and status, jam_plan, jam_progress) with BEFORE/jam_* and with AFTER/jam_*
# on fresh copies of one scene's data folder, then compare every output file
# and every stdout/stderr/exit status.  The code_version comment is the only
# line allowed to differ (it names the sources, which changed).
#
#   tests/analysis_same_bytes.sh BEFORE_BIN AFTER_BIN SCENE_DATA WORK [SCENE]
# e.g. (a build of the old sources kept in /var/tmp/h2/bin-before):
#   tests/analysis_same_bytes.sh /var/tmp/h2/bin-before build-h2/bin \
#       /var/tmp/jamfric-data/default /var/tmp/h2/same-bytes default
# SCENE_DATA is only read.  Exit 0 same bytes, 1 a difference (shown).
set -u
[ $# -ge 4 ] || { sed -n 2,16p "$0" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
abs() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
before=$(abs "$1") after=$(abs "$2") src=$(abs "$3") work=$(abs "$4") scene=${5:-default}
scene_file=$root/pipeline/scenes/$scene.scene
targets=$root/paper_targets/targets.tsv

# chain BIN OUT: every command on a fresh copy of the data, in the same
# folder for both builds (some outputs name paths); exit codes into OUT/rc.
chain() {
    local bin=$1 out=$2 d=$work/data
    rm -rf "$d" "$out" && cp -r "$src" "$d" && mkdir -p "$out" && chmod -R u+w "$d"
    ( cd "$d" || exit 1
      step() { local name=$1; shift; "$@" > "$out/$name.stdout" 2> "$out/$name.stderr"
               echo "$name $?" >> "$out/rc"; }
      # per point: the aggregate of its stats files (new names: the copies
      # of the old ones stay as they were)
      for pd in points/mu_*/p_*; do
          tag=$(echo "$pd" | tr / _)
          step "aggregate_$tag" "$bin/jam_aggregate" -o "$pd/point.new.tsv" \
              --cm "$pd/cm.new.tsv" --scatter "$pd/scatter.new.tsv" "$pd"/r*.stats.h5
      done
      step zero "$bin/jam_extrapolate" --points points.tsv --realizations realizations.tsv \
          --law hertz --range rule --p-max 1 -o zero.new.tsv
      step zero_all "$bin/jam_extrapolate" --points points.tsv \
          --realizations realizations.tsv --law hertz --range all -o zero_all.tsv
      step zero_p5e-4 "$bin/jam_extrapolate" --points points.tsv \
          --realizations realizations.tsv --law hertz --range all --p-max 5e-4 -o zero_p5e-4.tsv
      step zero_linear "$bin/jam_extrapolate" --points points.tsv \
          --realizations realizations.tsv --law linear --boot 50 --seed 7 -o zero_linear.tsv
      for v in .new _all _p5e-4; do
          step "muscale$v" "$bin/jam_muscale" --zero "zero$v.tsv" -o "muscale$v.tsv"
      done
      step muscale_opts "$bin/jam_muscale" --zero zero.new.tsv --small-mu-max 0.05 \
          --c-mu-max 0.5 --large-mu-min 3 --plateau-mu-min 50 -o muscale_opts.tsv
      step verify "$bin/jam_verify" --targets "$targets" --points points.tsv \
          --zero zero.new.tsv --muscale muscale.new.tsv \
          --alt all=zero_all.tsv,muscale_all.tsv --alt p5e-4=zero_p5e-4.tsv,muscale_p5e-4.tsv \
          --tsv verify.tsv
      step verify_strict "$bin/jam_verify" --targets "$targets" --points points.tsv \
          --zero zero.new.tsv --strict
      step log_summary "$bin/jam_log" summary --events events.jsonl
      step log_status "$bin/jam_log" status --events events.jsonl --expect 100
      printf '123 RUNNING\n# comment\n124 FAILED\n' > jobs.txt
      step log_status_slurm "$bin/jam_log" status --events events.jsonl --expect 100 \
          --slurm --jobs jobs.txt --queue-source test
      step plan "$bin/jam_plan" --scene "$scene_file" --events events.jsonl -j 2 --tsv plan.tsv
      for t in $(grep -o '"target":"[^"]*r00.h5"' events.jsonl | sort -u | head -5 |
                 cut -d'"' -f4); do
          step "progress_$(echo "$t" | md5sum | cut -c1-8)" "$bin/jam_progress" \
              --events events.jsonl --target "$t" --run some-run
      done
      # a run that planned its steps (count and ETA): the wrapper's events
      # of the log, tagged with a run, after one "planned" event per target
      grep -v '"kernel"' events.jsonl | grep -v '"status"' | grep '"tool":"jam_simulate"' |
          head -40 | sed 's/}$/,"run":"R1"}/' > run.tmp
      planned='{"time":"2026-12-15T18:30:00.000Z","event":"planned","tool":"jam_simulate"'
      { grep -o '"target":"[^"]*"' run.tmp | sort -u | sed "s/^/$planned,\"run\":\"R1\",/; s/\$/}/"
        cat run.tmp; } > planned.jsonl
      for t in $(grep '"exit"' run.tmp | grep -o '"target":"[^"]*"' | cut -d'"' -f4 | head -4); do
          step "progress_run_$(echo "$t" | md5sum | cut -c1-8)" "$bin/jam_progress" \
              --events planned.jsonl --target "$t" --run R1
      done
    )
    # every file the chain wrote (those not in the source folder, and the
    # tables it rewrote), with the code version line taken out
    ( cd "$d" && find . -type f | sort ) | while read -r f; do
        if [ ! -e "$src/$f" ] || ! cmp -s "$src/$f" "$d/$f"; then
            mkdir -p "$out/files/$(dirname "$f")"
            grep -v '^# code_version: ' "$d/$f" > "$out/files/$f"
        fi
    done
}

mkdir -p "$work" || exit 2
chain "$before" "$work/before"
chain "$after" "$work/after"
n=$(find "$work/after" -type f | wc -l)
if diff -r "$work/before" "$work/after"; then
    echo "same bytes: $n outputs (files, stdout, stderr, exit codes)" \
         "of $(wc -l < "$work/after/rc") commands"
    exit 0
fi
echo "DIFFERENT (above)"
exit 1
