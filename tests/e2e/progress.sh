#!/usr/bin/env bash
# progress.sh — what the main job prints, on the tiny scene:
#   one progress line per step ("[k/N] simulate mu=… p=… rNN   0.1 s   ETA …"),
#   counted over this make invocation, and no recipes; a rerun with nothing
#   to do prints nothing and `make -q figures` succeeds (no stamp, such as
#   build/code_version.txt, is remade); V=1 shows the recipes; a partial
#   rerun counts only its own steps; warnings stay visible (a packing that
#   did not converge); and jam_progress's ETA arithmetic on a made-up log.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch progress
mk_scene=tiny mk_data=$root/w
progress_re='^\[ *[0-9]+/[0-9]+\] '

mk -j2 figures > "$root/first.out" 2> "$root/first.err"
rc=$?
check "make figures on the tiny scene succeeds" '[ $rc -eq 0 ] || { tail -20 "$root/first.err"; false; }'
# tiny: 6 mu x 2 p x 2 realizations = 24 packings and 24 extractions, 12
# points, 2 + 2 tables, 4 figures
check "one progress line per step, 68 in all" '[ "$(grep -cE "$progress_re" "$root/first.out")" -eq 68 ]'
check "the count runs from 1 to 68, each number once" \
  '[ "$(sed -nE "s/^\[ *([0-9]+)\/68\].*/\1/p" "$root/first.out" | sort -n | tr "\n" " ")" = "$(seq -s " " 1 68) " ]'
check "a simulate line names the point and realization and gives CPU seconds" \
  'grep -qE "^\[ *[0-9]+/68\] simulate mu=0\.001 p=1e-3 r00 +[0-9]+\.[0-9] s( |$)" "$root/first.out"'
check "lines before the last carry an ETA, the last does not" \
  'grep -E "^\[ *[0-9]+/68\]" "$root/first.out" | grep -v "^\[68/68\]" | grep -qE "ETA [0-9.]+ (s|min|h)$" &&
   grep -E "^\[68/68\]" "$root/first.out" | grep -vq ETA'
check "no recipe is echoed" '! grep -qE "run_step\.sh|jam_simulate --scene|gnuplot -c" "$root/first.out" "$root/first.err"'
check "stdout holds only progress lines" '! grep -vE "$progress_re" "$root/first.out" | grep -q .'

out=$(mk -j2 figures 2>&1); rc=$?
check "a rerun with nothing to do succeeds and prints nothing (got: ${out:0:200})" '[ $rc -eq 0 ] && [ -z "$out" ]'
mk -q figures > /dev/null 2>&1; rc=$?
check "make -q figures exits 0 after a run (exit $rc)" '[ $rc -eq 0 ]'

rm "$root/w/tiny/figures/fig3.pdf"
out=$(mk figures 2>&1)
check "a partial rerun counts its own steps: [1/1] figure fig3.pdf" \
  'printf "%s\n" "$out" | grep -qE "^\[1/1\] figure fig3\.pdf +[0-9.]+ s$"'
check "...and echoes no recipe" '! printf "%s\n" "$out" | grep -q "gnuplot -c"'
rm "$root/w/tiny/figures/fig3.pdf"
out=$(mk V=1 figures 2>&1)
check "V=1 shows the recipe (run_step.sh and the gnuplot command)" \
  'printf "%s\n" "$out" | grep -q "^pipeline/run_step.sh .* gnuplot .*fig3.pdf -- gnuplot -c figures/fig3.gp"'
check "V=1 still prints the progress line" 'printf "%s\n" "$out" | grep -qE "^\[1/1\] figure fig3\.pdf"'

# Warnings stay visible: a launcher that runs the simulator and then
# reports exit 6 (not converged: the packing is kept and flagged).
unconverged=$root/unconverged_simulator
printf '#!/bin/sh\n"$@" || exit\necho "unconverged_simulator: as if the run hit its cap" >&2\nexit 6\n' > "$unconverged"
chmod +x "$unconverged"
rm "$root/w/tiny/points/mu_1/p_1e-4/r00.h5"
mk LAUNCH="$unconverged" figures > "$root/kept.out" 2> "$root/kept.err"
rc=$?
check "a packing that did not converge is kept: the run succeeds (exit $rc)" '[ $rc -eq 0 ]'
check "...the simulator's message and the pipeline's warning show on stderr" \
  'grep -q "^unconverged_simulator: as if" "$root/kept.err" &&
   grep -q "warning: .*mu_1/p_1e-4/r00.h5 did not converge (kept, flagged)" "$root/kept.err"'
check "...and its progress line says so, on stderr" \
  'grep -qE "^\[ *1/[0-9]+\] simulate mu=1 p=1e-4 r00 +[0-9.]+ s   not converged \(kept\)" "$root/kept.err"'

# The ETA arithmetic: run R plans four simulations; two ran side by side
# for 10 s with 10 CPU-seconds each, so the run uses 2 CPU-s per second and
# the two left (10 CPU-s each, from the tool's mean) need 10 s more.
log=$root/eta.jsonl
{
  for r in 00 01 02 03; do
    printf '{"time":"2026-01-01T00:00:00.000Z","event":"planned","tool":"jam_simulate","target":"o/points/mu_0.1/p_2e-5/r%s.h5","run":"R"}\n' $r
  done
  for r in 00 01; do
    printf '{"time":"2026-01-01T00:00:00.000Z","event":"start","tool":"jam_simulate","target":"o/points/mu_0.1/p_2e-5/r%s.h5","run":"R"}\n' $r
  done
  printf '{"time":"2026-01-01T00:00:05.000Z","event":"finish","tool":"jam_simulate","target":"o/points/mu_0.1/p_2e-5/r00.h5","steps":9}\n'
  for r in 00 01; do
    printf '{"time":"2026-01-01T00:00:10.000Z","event":"finish","tool":"jam_simulate","target":"o/points/mu_0.1/p_2e-5/r%s.h5","exit":0,"wall_s":10,"cpu_s":10.0,"run":"R"}\n' $r
  done
} > "$log"
line=$("$BUILD/bin/jam_progress" --events "$log" --run R --target o/points/mu_0.1/p_2e-5/r01.h5)
check "jam_progress: [2/4], the point, its CPU and ETA 10 s (got: $line)" \
  '[ "$line" = "[2/4] simulate mu=0.1 p=2e-5 r01              10.0 s   ETA 10 s" ]'
printf '{"time":"2026-01-01T00:00:12.000Z","event":"failure","tool":"jam_simulate","target":"o/points/mu_0.1/p_2e-5/r02.h5","exit":5,"wall_s":2,"cpu_s":2.0,"run":"R"}\n' >> "$log"
line=$("$BUILD/bin/jam_progress" --events "$log" --run R --target o/points/mu_0.1/p_2e-5/r02.h5)
check "jam_progress: a failed step says FAILED with its exit status (got: $line)" \
  'printf "%s" "$line" | grep -qE "^\[3/4\] simulate mu=0\.1 p=2e-5 r02 +2\.0 s   FAILED \(exit 5\)   ETA "'
"$BUILD/bin/jam_progress" --events "$log" --run R --target nowhere > /dev/null 2>&1; rc=$?
check "jam_progress: a target with no end event is an error (exit $rc)" '[ $rc -eq 4 ]'

finish progress.sh
