#!/usr/bin/env bash
# corruption_docs.sh TABLE.tsv — the corruption table of
# tests/e2e/corruption.sh (results/corruption/corruption.tsv) as a Markdown
# table for docs/ROBUSTNESS.md (`make docs`): per file type its reader, the
# flips and each outcome as a count and a fraction of the flips.
set -eu
[ $# -eq 1 ] && [ -r "$1" ] || { echo "usage: corruption_docs.sh TABLE.tsv" >&2; exit 2; }
awk -F'\t' '
function part(k) { return sprintf("%d (%.1f%%)", $c[k], 100 * $c[k] / $c["flips"]) }
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     print "| file | reader | bytes | flips | refused (exit ≠ 0, file named) | exit 0, same value | exit 0, changed value | crashed |"
     print "|---|---|---|---|---|---|---|---|"; next }
{ printf "| %s | `%s` | %d | %d | %s | %s | %s | %s |\n", $c["type"], $c["reader"], $c["bytes"],
         $c["flips"], part("refused"), part("same"), part("changed"), part("crashed") }' "$1"
