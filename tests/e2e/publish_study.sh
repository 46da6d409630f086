#!/usr/bin/env bash
# publish_study.sh — pipeline/publish_study.sh, the step that puts a study's
# tables into results/<study>/ for `make docs`: the one-table form and the
# several-files form (tables and a figure, `--` before the command), the
# PROVENANCE it writes (files, command without this machine's paths, commit, code versions, CPU), the CPU summed over
# the tables' distinct rows (a scene in two tables once), a republish
# replacing the folder whole, a missing file (exit 3, nothing written) and
# a bad call (exit 2); the environment in PROVENANCE (compiler, HDF5, GSL,
# gnuplot, glibc, CPU, the work tree), and a work tree with uncommitted
# changes refused (exit 4, nothing written) unless ALLOW_DIRTY=1, which
# PROVENANCE then says.  It runs in a git repository of its own (the
# scripts copied into it), so the state of this work tree does not matter.
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch publish_study
repo=$root/repo
mkdir -p "$repo/pipeline"
cp "$here/../../pipeline/publish_study.sh" "$here/../../pipeline/environment.sh" "$repo/pipeline/"
cd "$repo" || exit 1
git init -q . && git add pipeline &&
  git -c user.name=t -c user.email=t@t commit -qm scripts || { echo "FAIL - no git repository"; exit 1; }
unset ALLOW_DIRTY
P=pipeline/publish_study.sh
# two protocol-like tables sharing the reference scene's row (N 500, omega0 0.06)
hdr='N\tomega0\tdamp_initial\tdamp_final\tmu\tp_target\tn_real\tn_dropped\tcpu_s\n'
printf "# tool: t\n# code_version: src-aaaaaaaaaaaa\n$hdr"'500\t0.06\t0.1\t0.1\t0.1\t5e-06\t8\t0\t10\n500\t0.6\t0.1\t0.1\t0.1\t5e-06\t7\t1\t20\n' > "$root/rate.tsv"
printf "# tool: t\n# code_version: src-cccccccccccc\n# scene drag_ref: code_version: src-bbbbbbbbbbbb input_code_version: src-bbbbbbbbbbbb\n$hdr"'500\t0.06\t0.1\t0.1\t0.1\t5e-06\t8\t0\t10\n500\t0.06\t0.1\t0.3\t0.1\t5e-06\t8\t0\t5\n' > "$root/drag.tsv"
echo png > "$root/fig.png"
D=$root/results/protocol
$P "$D" "$root/rate.tsv" "$root/drag.tsv" "$root/fig.png" -- make protocol > /dev/null 2>&1
check "several files: all copied" "[ -s $D/rate.tsv ] && [ -s $D/drag.tsv ] && [ -s $D/fig.png ]"
check "PROVENANCE names the files and the command" \
    "grep -qx 'files: rate.tsv drag.tsv fig.png' $D/PROVENANCE && grep -qx 'command: make protocol' $D/PROVENANCE"
# 8 x 10 + 8 x 20 + 8 x 5 = 280: the reference's row, in both tables, once
check "CPU over the distinct rows (a scene in two tables once): 280 s" "grep -q '^cpu: 280 CPU s' $D/PROVENANCE"
check "code versions: each scene's, else the table's own" \
    "grep -qx 'code versions: rate.tsv src-aaaaaaaaaaaa;drag_ref src-bbbbbbbbbbbb' $D/PROVENANCE"
check "the commit is named" "grep -q '^commit: [0-9a-f]\\{40\\}' $D/PROVENANCE"
check "the work tree: clean" "grep -qx 'work tree: clean' $D/PROVENANCE"
check "the environment: compiler, HDF5, GSL, gnuplot, glibc, CPU" \
    "grep -q '^compiler: .*[0-9]' $D/PROVENANCE && grep -qx 'hdf5: $(pkg-config --modversion hdf5)' $D/PROVENANCE &&
     grep -qx 'gsl: $(pkg-config --modversion gsl)' $D/PROVENANCE && grep -q '^gnuplot: [0-9]' $D/PROVENANCE &&
     grep -q '^glibc: 2\.' $D/PROVENANCE && grep -q '^cpu: .' $D/PROVENANCE"
# uncommitted changes: refused, nothing written; ALLOW_DIRTY=1 publishes, marked
echo '# changed' >> pipeline/publish_study.sh
$P "$root/results/d" "$root/rate.tsv" make d > /dev/null 2> "$root/err"; rc=$?
check "a dirty work tree: refused (exit 4), said, nothing written" \
    "[ $rc = 4 ] && grep -q 'uncommitted changes.*publish_study.sh.*ALLOW_DIRTY=1' $root/err && [ ! -e $root/results/d ]"
ALLOW_DIRTY=1 $P "$root/results/d" "$root/rate.tsv" make d > /dev/null 2>&1; rc=$?
check "ALLOW_DIRTY=1: published, PROVENANCE says so" \
    "[ $rc = 0 ] && grep -q '^work tree: uncommitted changes.*published with ALLOW_DIRTY=1' $root/results/d/PROVENANCE"
git checkout -q pipeline/publish_study.sh
$P "$D" "$root/drag.tsv" make again > /dev/null 2>&1
printf '# tool: t\ntrace\tsteps\nx\t5\n' > "$root/cone.tsv"
$P "$root/results/c" "$root/cone.tsv" make c > /dev/null 2>&1
check "a table without cpu_s: the CPU is said to be not in the tables, not 0" \
    "grep -qx 'cpu: not in the tables (no row with cpu_s and n_real)' $root/results/c/PROVENANCE"
check "one-table form; a republish replaces the folder whole" \
    "[ -s $D/drag.tsv ] && [ ! -e $D/rate.tsv ] && grep -qx 'command: make again' $D/PROVENANCE"
$P "$D" "$root/drag.tsv" -- make -j2 BUILD=build DATA=/var/tmp/run1 /var/tmp/run1/marginal/m.tsv > /dev/null 2>&1
check "no path of this machine in the command: an absolute DATA= reads <data>, wherever it recurs" \
    "grep -qx 'command: make -j2 BUILD=build DATA=<data> <data>/marginal/m.tsv' $D/PROVENANCE"
$P "$D" "$root/drag.tsv" -- make -j2 "R=02 03" "a b" branches > /dev/null 2>&1
check "an argument with a space is quoted, so the command runs as written" \
    "grep -qx \"command: make -j2 R='02 03' 'a b' branches\" $D/PROVENANCE"
$P "$root/results/x" "$root/none.tsv" -- make x > /dev/null 2> "$root/err"; rc=$?
check "a missing file: exit 3, named, nothing written" \
    "[ $rc = 3 ] && grep -q none.tsv $root/err && [ ! -e $root/results/x ]"
$P "$root/results/y" "$root/rate.tsv" -- > /dev/null 2>&1; rc=$?
check "no command: exit 2" "[ $rc = 2 ] && [ ! -e $root/results/y ]"
finish publish_study
