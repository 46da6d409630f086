#!/usr/bin/env bash
# verify_compare.sh [--counted] SCENE... — the verdict tables results/SCENE/verify.tsv of
# several scenes side by side, the README's table (a renderer of `make docs`, pipeline/docs.mk):
# target, the paper's value v ± t (headed "paper's value", not to be read as the
# scene paper), then per scene "x ± e VERDICT" (the verdict alone
# where there is no value: NOT CHECKED, or a refused or missing fit), targets
# in the first table's order; below,
# each scene's counts as `make verify` prints them (a target shown, not
# counted, column counted = no, is marked "(shown)" and in no count;
# --counted leaves such targets out of the table).  Columns of VERIFY.tsv:
# docs/FORMATS.md section 6a (pipeline/verify_table.sh renders one).
# Run from the repository root.  Exit: 0 ok, 2 usage (or no such table),
# 3 a column missing.
set -euo pipefail
counted_only=0
[ "${1:-}" = --counted ] && { counted_only=1; shift; }
[ $# -ge 1 ] || { echo "usage: verify_compare.sh [--counted] SCENE..." >&2; exit 2; }
args=()
for a in "$@"; do
    [ -r "results/$a/verify.tsv" ] || { echo "verify_compare.sh: results/$a/verify.tsv: cannot read" >&2; exit 2; }
    args+=("$a=results/$a/verify.tsv")
done
awk -F'\t' -v counted_only=$counted_only -f "$(dirname "$0")/docs_fmt.awk" -f /dev/fd/3 "${args[@]}" 3<<'AWK'
BEGIN { for (i = 1; i < ARGC; i++) { n = index(ARGV[i], "="); name[i] = substr(ARGV[i], 1, n - 1); ARGV[i] = substr(ARGV[i], n + 1) } }
FNR == 1 { f++; h = 0 }
/^#/ { next }
!h { delete c; for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     split("name value tol verdict x e", k, " ")
     for (i in k) if (!(k[i] in c)) { print "verify_compare.sh: " FILENAME ": no column " k[i] > "/dev/stderr"; bad = 1; exit 3 }
     next }
{ t = $c["name"]
  shown = ("counted" in c) && $c["counted"] == "no"
  if (f == 1 && !(shown && counted_only)) { order[++nt] = t; paper[t] = $c["value"] " ± " $c["tol"] }
  cell[f, t] = ($c["x"] == "nan" ? $c["verdict"] : g4pm($c["x"], $c["e"]) " " $c["verdict"]) \
               (shown ? " (shown)" : "")
  if (!shown) count[f, $c["verdict"]]++ }
END {
    if (bad) exit 3
    printf "| target | paper's value |"; for (j = 1; j <= f; j++) printf " %s |", name[j]
    printf "\n|---|---|"; for (j = 1; j <= f; j++) printf "---|"
    printf "\n"
    for (i = 1; i <= nt; i++) {
        printf "| %s | %s |", order[i], paper[order[i]]
        for (j = 1; j <= f; j++) printf " %s |", ((j, order[i]) in cell) ? cell[j, order[i]] : "—"
        printf "\n"
    }
    printf "\n"
    for (j = 1; j <= f; j++)
        printf "%s: `verify: %d passed, %d failed, %d unresolved, %d not checked`%s\n", name[j],
            count[j, "PASS"], count[j, "FAIL"], count[j, "UNRESOLVED"], count[j, "NOT CHECKED"], j < f ? ";" : ""
}
AWK
