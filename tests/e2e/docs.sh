#!/usr/bin/env bash
# docs.sh — the docs' tables are what `make docs` renders from the committed
# results (pipeline/docs.mk, pipeline/render_docs.sh).  First the renderer on
# a synthetic page: a block is filled from its table, a hand-edited number is
# named as stale (FILE:LINE, exit 1) and `make docs` restores it, an
# unchanged page is not rewritten, and a bad page is refused (exit 3, named:
# an unclosed block, a nested one, a command that is not a pipeline/*.sh
# renderer, a renderer that fails).  The first run's cost renderer on
# synthetic tables, a published points table's rows (points_docs.sh), and
# the README's example progress line against the steps a default
# `make figures` plans.  Then the real check: `make docs-check`'s
# command on README.md and docs/*.md passes, so no docs table differs from
# results/<study>/.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/lib/check.sh"
workdir docs
cd "$root" || exit 1
R=pipeline/render_docs.sh

# a study table as jam_study_table damping writes it (the columns study_docs.sh reads)
T=$tmp/damping.tsv
{ echo "# tool: jam_study_table damping"
  printf '%s\t' variant mu p_target damp_initial damp_final damp_switch_ke n_real n_dropped z z_se n_m n_m_se \
      f_m f_m_se phi_pR phi_pR_se iso iso_se; echo cpu_s
  printf 'default\t0.01\t2e-05\t0.1\t0.1\t0.1\t3\t0\t4.1\t0.007\t0.855\t0.026\t0.417\t0.012\t0.8367\t0.0026\t0.245\t0.02\t7.4\n'
  printf 'default\t1000\t2e-05\t0.1\t0.1\t0.1\t3\t0\t3.13\t0.006\t0\t0\t0\t0\t0.76\t0.0041\t0.13\t0.006\t7.4\n'
  printf 'late\t0.01\t2e-05\t0.01\t0.1\t0.0001\t1\t2\t3.196\tnan\t0.028\tnan\t0.018\tnan\t0.7696\tnan\t0.167\tnan\t31.6\n'
} > "$T"
P=$tmp/page.md
{ echo "# A page"; echo "text before"; echo "<!-- make docs: pipeline/study_docs.sh damping $T -->"
  echo "| old | table |"; echo "<!-- end make docs -->"; echo "text after"; } > "$P"
"$R" "$P" > "$tmp/out" 2>&1 && grep -q "1 blocks rendered, rewritten" "$tmp/out" \
    && ok "render: the block is rewritten" || bad "render: $(cat "$tmp/out")"
grep -q '^| default 0.1 | 0.01 | 4.100 ± 0.007 | 0.855 ± 0.026 | 0.417 ± 0.012 | 0.8367 ± 0.0026 | 0.245 ± 0.020 | 7.4 |$' "$P" \
    && ok "render: the row holds the table's numbers" || bad "render: row: $(grep default "$P")"
grep -q '^|  | 10³ | 3.130 ± 0.006 | 0 | 0 | 0.7600 ± 0.0041 | 0.130 ± 0.006 | 7.4 |$' "$P" \
    && ok "render: 1000 as 10³, a zero as 0, the label once per variant" || bad "render: 10³ row"
grep -q '^| late 0.01 → 0.1 once KE/N < 10⁻⁴p | 0.01 | 3.196 (1 of 3) | 0.028 |' "$P" \
    && ok "render: a switch and a dropped realization said" || bad "render: late row: $(grep late "$P")"
[ "$(head -2 "$P" | tail -1)" = "text before" ] && [ "$(tail -1 "$P")" = "text after" ] && ! grep -q 'old | table' "$P" \
    && ok "render: the text around the block kept, the old table gone" || bad "render: text around the block"
"$R" --check "$P" > "$tmp/out" 2>&1 && ok "check: a rendered page passes" || bad "check: $(cat "$tmp/out")"
touch -d '2000-01-01' "$P"
"$R" "$P" > /dev/null 2>&1 && [ "$(stat -c %Y "$P")" = "$(date -d 2000-01-01 +%s)" ] \
    && ok "render: an unchanged page is not rewritten" || bad "render: an unchanged page was rewritten"
sed -i 's/4.100 ± 0.007/4.101 ± 0.007/' "$P"
"$R" --check "$P" > "$tmp/out" 2>&1; rc=$?
{ [ $rc = 1 ] && grep -q "^$P:3: stale: pipeline/study_docs.sh damping" "$tmp/out" && grep -q '4.101' "$P"; } \
    && ok "check: a hand-edited number -> exit 1, FILE:LINE named, nothing written" || bad "check: edited number -> exit $rc: $(cat "$tmp/out")"
"$R" "$P" > /dev/null 2>&1 && "$R" --check "$P" > /dev/null 2>&1 && ok "render: restores the table" || bad "render: did not restore"
refuse() {   # refuse LABEL MESSAGE PAGE-LINES...
    local label=$1 msg=$2; shift 2
    printf '%s\n' "$@" > "$tmp/bad.md"; cp "$tmp/bad.md" "$tmp/bad.orig"
    "$R" "$tmp/bad.md" > "$tmp/out" 2>&1; local rc=$?
    { [ $rc = 3 ] && grep -qF -- "$msg" "$tmp/out" && cmp -s "$tmp/bad.md" "$tmp/bad.orig"; } \
        && ok "refused: $label (exit 3, named, untouched)" || bad "$label: exit $rc: $(cat "$tmp/out")"
}
refuse "an unclosed block" "bad.md:2: block not closed" "x" "<!-- make docs: pipeline/study_docs.sh damping $T -->" "| a |"
refuse "a nested block" "bad.md:3: a block inside the block of line 2" "x" "<!-- make docs: pipeline/study_docs.sh damping $T -->" \
    "<!-- make docs: pipeline/study_docs.sh damping $T -->" "<!-- end make docs -->"
refuse "an end without a begin" "bad.md:1: '<!-- end make docs -->' without a block" "<!-- end make docs -->"
refuse "a command that is not a renderer" "not an allowed renderer" "<!-- make docs: rm -rf $tmp/x -->" "<!-- end make docs -->"
refuse "shell syntax in the arguments" "not an allowed renderer" "<!-- make docs: pipeline/study_docs.sh damping $T;touch $tmp/x -->" "<!-- end make docs -->"
refuse "a renderer that fails" "bad.md:1: 'pipeline/study_docs.sh damping $tmp/none.tsv' failed" \
    "<!-- make docs: pipeline/study_docs.sh damping $tmp/none.tsv -->" "<!-- end make docs -->"
[ ! -e "$tmp/x" ] && ok "no command of a refused page ran" || bad "a refused page ran a command"

# ---- the protocol study's renderer (pipeline/protocol_docs.sh) ----------------
Q=$tmp/rate.tsv
{ echo "# tool: jam_protocol_table"
  printf '%s\t' N inv_N omega0 damp_initial damp_final mu p_target n_real n_dropped d d_se z z_se n_m n_m_se \
      phi_pR phi_pR_se n_pairs dd dd_se dz dz_se dn_m dn_m_se dphi_pR dphi_pR_se n_real_needed; echo cpu_s
  printf '500\t0.002\t0.06\t0.1\t0.1\t0.1\t5e-06\t8\t0\t0.2\t0.03\t3.7\t0.01\t0.5\t0.02\t0.82\t0.001\t8\t0\t0\t0\t0\t0\t0\t0\t0\t8\t20\n'
  printf '500\t0.002\t0.6\t0.1\t0.1\t0.1\t5e-06\t7\t1\t0.1\t0.03\t3.7\t0.01\t0.6\t0.02\t0.82\t0.001\t7\t-0.1\t0.02\t0\t0.01\t0.1\t0.02\t-0.0012\t0.0004\t9\t30\n'
} > "$Q"
out=$(pipeline/protocol_docs.sh rate "$Q")
grep -q '^| 0.1 | 5e-06 | 0.06 | 0.200 ± 0.030 | ref | 3.700 ± 0.010 | 0.500 ± 0.020 | 0.8200 ± 0.0010 | ref | 8 | 8 | 20.0 |$' <<< "$out" \
    && ok "protocol_docs.sh rate: the reference row says ref" || bad "protocol_docs.sh rate: $out"
grep -q '| 0.6 | 0.100 ± 0.030 | −0.100 ± 0.020 | 3.700 ± 0.010 (7 of 8) |.*| −0.0012 ± 0.0004 | 7 | 9 | 30.0 |$' <<< "$out" \
    && ok "protocol_docs.sh rate: a variant's paired differences, signs as U+2212, a dropped realization said" \
    || bad "protocol_docs.sh rate variant: $out"
cut -f 1-9 "$Q" > "$tmp/short.tsv"
pipeline/protocol_docs.sh rate "$tmp/short.tsv" > /dev/null 2> "$tmp/err"; rc=$?
[ $rc = 3 ] && grep -q "protocol_docs.sh: $tmp/short.tsv: no column d" "$tmp/err" \
    && ok "protocol_docs.sh: a missing column -> exit 3, named" || bad "protocol_docs.sh missing column: exit $rc $(cat "$tmp/err")"

# ---- a published points table's rows (pipeline/points_docs.sh) ----------------
mkdir -p "$tmp/repo/results/s"
{ echo "# tool: jam_aggregate"; printf 'mu\tp_target\tz\tz_se\tn_m_jump\tn_m_jump_se\tf\n'
  printf '0.001\t5e-06\t4.0819\t0.0039\t-0.5\t0.14\t7\n0.001\t2e-05\t4.1491\t0.0029\tnan\tnan\t8\n1\t5e-06\t3.5\t0.01\t0.2\t0.1\t9\n'
} > "$tmp/repo/results/s/points.tsv"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" s mu=1e-3 p_target z n_m_jump f 2>&1)
[ "$out" = "$(printf '| p_target | z | n_m_jump | f |\n|---|---|---|---|\n| 5e-06 | 4.082 ± 0.0039 | -0.5 ± 0.14 | 7 |\n| 2e-05 | 4.149 ± 0.0029 | nan | 8 |')" ] \
    && ok "points_docs.sh: the rows of mu = 1e-3 (as numbers), x ± se where a _se column is, nan kept" || bad "points_docs.sh: $out"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" s mu=0.002 z 2>&1); rc=$?
[ $rc = 3 ] && [ "$out" = "points_docs.sh: results/s/points.tsv: no row with mu=0.002" ] \
    && ok "points_docs.sh: no matching row -> exit 3, named, no table" || bad "points_docs.sh no row: exit $rc: $out"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" s mu=1 zz 2>&1); rc=$?
[ $rc = 3 ] && [ "$out" = "points_docs.sh: results/s/points.tsv: no column zz" ] \
    && ok "points_docs.sh: a missing column -> exit 3, named" || bad "points_docs.sh no column: exit $rc: $out"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" none z 2>&1); rc=$?
[ $rc = 2 ] && ok "points_docs.sh: no such scene -> exit 2" || bad "points_docs.sh no scene: exit $rc: $out"
cp "$tmp/repo/results/s/points.tsv" "$tmp/repo/results/s/other.tsv"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" results/s/other.tsv mu=1 z 2>&1)
[ "$out" = "$(printf '| z |\n|---|\n| 3.5 ± 0.01 |')" ] \
    && ok "points_docs.sh: a table named by its path (.tsv) is read as it is" || bad "points_docs.sh path: $out"
out=$(cd "$tmp/repo" && "$root/pipeline/points_docs.sh" results/s/none.tsv z 2>&1); rc=$?
[ $rc = 2 ] && ok "points_docs.sh: no such table -> exit 2" || bad "points_docs.sh no table: exit $rc: $out"

# ---- the real docs -------------------------------------------------------------
# ---- the first run's cost (pipeline/first_hour_docs.sh) -------------------
C=$tmp/cost.tsv F=$tmp/first_hour.tsv
cost_tsv() {   # cost_tsv DONE TOTAL CPU PRED_DONE PRED_TOTAL: jam_plan --actual's header lines
    printf '# tool: jam_plan --actual\n# scene: pipeline/scenes/default.scene\n# done: %s of %s packings\n' "$1" "$2"
    printf '# cpu_done_s: %s\n# pred_done_s: %s\n# pred_total_s: %s\nmu\tp_target\n0.1\t2e-05\n' "$3" "$4" "$5"
}
cost_tsv 88 88 1230 1140 1140 > "$C"
printf '# tool: pipeline/first_hour.sh\nitem\tvalue\tunit\ndebian_packages\t141\tpackages\ndownload_mb\t103\tMB\ninstalled_mb\t380\tMB\nbuild_mb\t8\tMB\ndata_mb\t9\tMB\n' > "$F"
out=$(pipeline/first_hour_docs.sh "$C" "$F" 2>&1)
{ grep -q "141 packages (103 MB download, 380 MB installed)" <<< "$out" &&
  grep -q "makes the default scene, 88 packings: 20.5 CPU-min,$" <<< "$out" &&
  grep -q "^about 10 min on two free cores, 17 MB of disk (from .$C., .$F.)" <<< "$out"; } \
    && ok "first_hour_docs.sh: a whole run's CPU, the packages and the disk" || bad "first_hour_docs.sh: $out"
cost_tsv 44 88 600 500 1000 > "$C"
out=$(pipeline/first_hour_docs.sh "$C" "$F" 2>&1)
grep -q "88 packings (44 measured, the rest from .make plan.): 20.0 CPU-min,$" <<< "$out" \
    && ok "first_hour_docs.sh: a part of a run scaled by its measured/predicted ratio, and says so" || bad "first_hour_docs.sh partial: $out"
grep -v '^data_mb' "$F" > "$tmp/fh_short.tsv"
out=$(pipeline/first_hour_docs.sh "$C" "$tmp/fh_short.tsv" 2>&1); rc=$?
[ $rc = 3 ] && grep -q "no item data_mb" <<< "$out" && ok "first_hour_docs.sh: a missing item named (exit 3)" \
    || bad "first_hour_docs.sh missing item: exit $rc: $out"
grep -v '^# cpu_done_s' "$C" > "$tmp/cost_short.tsv"
out=$(pipeline/first_hour_docs.sh "$tmp/cost_short.tsv" "$F" 2>&1); rc=$?
[ $rc = 3 ] && grep -q "cost_short.tsv: no # scene:" <<< "$out" && ok "first_hour_docs.sh: a cost table without its lines refused (exit 3)" \
    || bad "first_hour_docs.sh short cost: exit $rc: $out"

# ---- what runs cost (pipeline/scene_cost_docs.sh) --------------------------
# a whole run: 88 packings, 1230 s (0.34 h; 615 s = 0.17 h on two cores),
# 14.0 s each, 1230 / 1140 = 1.079; a part: 44 of 88, 600 s over a predicted
# 500, so the whole at that ratio is 1000 * 600 / 500 = 1200 s = 0.33 h
mkdir -p "$tmp/whole" "$tmp/part"
cost_tsv 88 88 1230 1140 1140 > "$tmp/whole/cost.tsv"
cost_tsv 44 88 600 500 1000 > "$tmp/part/cost.tsv"
out=$(pipeline/scene_cost_docs.sh "$tmp/whole/cost.tsv" "$tmp/part/cost.tsv" 2>&1)
{ [ "$(sed -n 1p <<< "$out")" = "| run | scene | packings | CPU | per packing | on two cores | measured / predicted |" ] &&
  [ "$(sed -n 3p <<< "$out")" = '| `whole` | `default` | 88 | 0.34 h | 14.0 s | 0.17 h | 1.079 |' ] &&
  [ "$(sed -n 4p <<< "$out")" = '| `part` | `default` | 44 of 88 | 0.17 h (all at that ratio: 0.33 h) | 13.6 s | 0.08 h | 1.200 |' ] &&
  [ "$(wc -l <<< "$out")" -eq 4 ]; } \
    && ok "scene_cost_docs.sh: a whole run and a part, a row each, the part's whole at its ratio" || bad "scene_cost_docs.sh: $out"
out=$(pipeline/scene_cost_docs.sh "$tmp/whole/cost.tsv" "$tmp/cost_short.tsv" 2>/dev/null); rc=$?
err=$(pipeline/scene_cost_docs.sh "$tmp/whole/cost.tsv" "$tmp/cost_short.tsv" 2>&1 >/dev/null)
[ $rc = 3 ] && [ -z "$out" ] && grep -q "cost_short.tsv: no # scene:" <<< "$err" \
    && ok "scene_cost_docs.sh: a table without jam_plan's head lines named (exit 3), no table printed" || bad "scene_cost_docs.sh short: exit $rc: $out $err"
out=$(pipeline/scene_cost_docs.sh 2>&1); rc=$?
[ $rc = 2 ] && ok "scene_cost_docs.sh: no table -> exit 2" || bad "scene_cost_docs.sh no args: exit $rc"

# ---- the README's example progress line counts what a default run counts --
# (the steps pipeline/plan_run.sh plans: the run_step.sh lines of make's dry
# run of `make figures` on the default scene, from its grid alone)
mkdir -p "$tmp/plan/default"
if [ -x build/bin/jam_scene ] && build/bin/jam_scene grid pipeline/scenes/default.scene > "$tmp/plan/default/grid.mk"; then
    steps=$(make --no-print-directory -n JAM_PLANNING=1 SCENE=default DATA="$tmp/plan" figures 2>/dev/null | grep -c '^pipeline/run_step.sh ')
    ex=$(grep -o '`\[[0-9]*/[0-9]*\] simulate' README.md | head -1 | sed 's/.*\/\([0-9]*\)\].*/\1/')
    [ -n "$ex" ] && [ "$ex" = "$steps" ] && ok "README's example progress line counts $ex steps, as a default make figures plans" \
        || bad "README's example progress line counts ${ex:-no} steps; make figures on the default scene plans $steps"
else bad "no build/bin/jam_scene to plan the default scene (make it first)"; fi

size=$(wc -c < README.md)
[ "$size" -le 8000 ] && ok "README.md is $size bytes (<= 8000; detail goes to docs/)" || bad "README.md is $size bytes, over 8000"
nblocks=$(cat README.md docs/*.md | grep -c '^<!-- make docs: ')
[ "$nblocks" -ge 3 ] && ok "README.md and docs/*.md hold $nblocks generated blocks" || bad "only $nblocks generated blocks in the docs"
# a published table names its inputs relative to itself or to the
# repository, never by this machine's folders (a clone has none of them)
leak=$(grep -nE '^# [a-z_ ]+: (/|(\.\./){3,})' results/*/*.tsv | head -3)
[ -z "$leak" ] && ok "results/*/*.tsv: no input named by an absolute or out-of-tree path" \
    || bad "results tables point outside the repository: $leak"
# (the command of `make docs-check`, pipeline/docs.mk, without the make: the
# includes of the Makefile would build the tools first)
"$R" --check README.md docs/*.md > "$tmp/out" 2>&1 \
    && ok "docs-check: every docs table is what make docs renders from results/" \
    || { bad "docs-check:"; head -30 "$tmp/out"; }

finish docs.sh
