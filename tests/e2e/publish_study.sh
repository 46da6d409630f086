#!/usr/bin/env bash
# publish_study.sh — pipeline/publish_study.sh, the step that puts a study's
# tables into results/<study>/ for `make docs`: the one-table form and the
# several-files form (tables and a figure, `--` before the command), the
# PROVENANCE it writes (files, command, commit, CPU), the CPU summed over
# the tables' distinct rows (a scene in two tables once), a republish
# replacing the folder whole, a missing file (exit 3, nothing written) and
# a bad call (exit 2).
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch publish_study
cd "$(cd "$here/../.." && pwd)" || exit 1
P=pipeline/publish_study.sh
# two protocol-like tables sharing the reference scene's row (N 500, omega0 0.06)
hdr='N\tomega0\tdamp_initial\tdamp_final\tmu\tp_target\tn_real\tn_dropped\tcpu_s\n'
printf "# tool: t\n$hdr"'500\t0.06\t0.1\t0.1\t0.1\t5e-06\t8\t0\t10\n500\t0.6\t0.1\t0.1\t0.1\t5e-06\t7\t1\t20\n' > "$root/rate.tsv"
printf "# tool: t\n$hdr"'500\t0.06\t0.1\t0.1\t0.1\t5e-06\t8\t0\t10\n500\t0.06\t0.1\t0.3\t0.1\t5e-06\t8\t0\t5\n' > "$root/drag.tsv"
echo png > "$root/fig.png"
D=$root/results/protocol
$P "$D" "$root/rate.tsv" "$root/drag.tsv" "$root/fig.png" -- make protocol > /dev/null 2>&1
check "several files: all copied" "[ -s $D/rate.tsv ] && [ -s $D/drag.tsv ] && [ -s $D/fig.png ]"
check "PROVENANCE names the files and the command" \
    "grep -qx 'files: rate.tsv drag.tsv fig.png' $D/PROVENANCE && grep -qx 'command: make protocol' $D/PROVENANCE"
# 8 x 10 + 8 x 20 + 8 x 5 = 280: the reference's row, in both tables, once
check "CPU over the distinct rows (a scene in two tables once): 280 s" "grep -q '^cpu: 280 CPU s' $D/PROVENANCE"
check "the commit is named" "grep -q '^commit: [0-9a-f]\\{40\\}' $D/PROVENANCE"
$P "$D" "$root/drag.tsv" make again > /dev/null 2>&1
check "one-table form; a republish replaces the folder whole" \
    "[ -s $D/drag.tsv ] && [ ! -e $D/rate.tsv ] && grep -qx 'command: make again' $D/PROVENANCE"
$P "$root/results/x" "$root/none.tsv" -- make x > /dev/null 2> "$root/err"; rc=$?
check "a missing file: exit 3, named, nothing written" \
    "[ $rc = 3 ] && grep -q none.tsv $root/err && [ ! -e $root/results/x ]"
$P "$root/results/y" "$root/rate.tsv" -- > /dev/null 2>&1; rc=$?
check "no command: exit 2" "[ $rc = 2 ] && [ ! -e $root/results/y ]"
finish publish_study
