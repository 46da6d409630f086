#!/usr/bin/env bash
# verify_table.sh [--short] VERIFY.tsv — the verdict table of `make verify`
# (build/<scene>/verify.tsv, docs/FORMATS.md §6a) as a Markdown table for
# the docs: target, the paper's v ± t, ours x ± e, Δ/σ, verdict, and (unless
# --short) the values under the other p -> 0 ranges when the table has them.
# A target shown, not counted (column counted = no) is marked so and left
# out of the summary line.
set -eu
short=0
[ "${1:-}" = "--short" ] && { short=1; shift; }
[ $# -eq 1 ] && [ -r "$1" ] || { echo "usage: verify_table.sh [--short] VERIFY.tsv" >&2; exit 2; }
awk -F'\t' -v short="$short" -f "$(dirname "$0")/docs_fmt.awk" -f /dev/fd/3 "$1" 3<<'AWK'
function xe(x, e) { return x == "nan" ? "—" : g4pm(x, e) }
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     nalt = 0
     if (!short) for (i = 1; i <= NF; i++) if ($i ~ /_verdict$/) { a = $i; sub(/_verdict$/, "", a); alt[++nalt] = a }
     printf "| target | paper | ours | Δ/σ | verdict |"
     for (k = 1; k <= nalt; k++) printf " %s p → 0 range |", alt[k]
     printf "\n|---|---|---|---|---|"
     for (k = 1; k <= nalt; k++) printf "---|"
     printf "\n"; next }
{ dz = $c["delta_over_sigma"] == "nan" ? "—" : sprintf("%.2f", $c["delta_over_sigma"])
  shown = ("counted" in c) && $c["counted"] == "no"
  printf "| %s | %s ± %s (%s) | %s | %s | %s%s |", $c["name"], $c["value"], $c["tol"], $c["tol_by"],
         xe($c["x"], $c["e"]), dz, $c["verdict"], shown ? " (shown, not counted)" : ""
  for (k = 1; k <= nalt; k++) {
      vd = $c[alt[k] "_verdict"]
      printf " %s |", vd == "-" ? "" : xe($c[alt[k] "_x"], $c[alt[k] "_e"]) " " vd }
  printf "\n"
  if (!shown) n[$c["verdict"]]++ }
END { printf "\nverify: %d passed, %d failed, %d unresolved, %d not checked\n",
      n["PASS"], n["FAIL"], n["UNRESOLVED"], n["NOT CHECKED"] }
AWK
