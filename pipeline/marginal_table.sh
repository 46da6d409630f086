#!/usr/bin/env bash
# marginal_table.sh OUT PAIR_TABLE... — the marginal-line study's summary
# (pipeline/marginal.mk): from each jam_protocol_table of one variant scene
# against its reference (two rows per (mu, p), in the table's sort order,
# which does not say which is whose), the variant's rows with the scene's
# name in a first column, and each reference's own rows once (named by the
# table's "# reference:" line).  The reference's row of a point is the one whose
# differences from the reference (every d* column) are exactly 0 and whose
# n_pairs equals its n_real; where both rows are such (a variant identical
# to its reference at that point), they are the same numbers and one is kept.
# Every table must have the same columns; the '#' lines of the first are
# kept (the column docs), with one "# inputs:" line per table.
# Exit: 0 ok, 2 usage, 3 bad input (names the table); nothing is written on error.
set -eu -o pipefail
[ $# -ge 2 ] || { echo "usage: $0 OUT PAIR_TABLE..." >&2; exit 2; }
out=$1; shift
die() { echo "marginal_table.sh: $*" >&2; rm -f "$out.tmp"; exit 3; }
header= refs=
{
    echo "# tool: marginal_table.sh"
    for t in "$@"; do echo "# inputs: $(basename "$t")"; done
    { grep -h '^# code_version: ' "$@" 2>/dev/null || true; } | sort -u   # the inputs' code versions (a missing input: below)
    echo "# col scene: -, the variant's study scene (its reference: the first dir of its table)"
    grep '^# col ' "$1"
    echo "# col ref_cpu_s: s, the reference's mean CPU per packing at the same (mu, p)"
    echo "# col cpu_ratio: 1, cpu_s / ref_cpu_s"
} > "$out.tmp"
for t in "$@"; do
    [ -f "$t" ] || die "$t: no such table"
    h=$(awk '!/^#/ { print; exit }' "$t")   # (not grep | head: SIGPIPE under pipefail)
    [ -n "$h" ] || die "$t: no header line"
    if [ -z "$header" ]; then header=$h; printf 'scene\t%s\tref_cpu_s\tcpu_ratio\n' "$h" >> "$out.tmp"; fi
    [ "$h" = "$header" ] || die "$t: its columns differ from $1's"
    scene=$(basename "$t" .tsv)
    ref=$(sed -n 's|^# reference: \(.*\)/realizations.tsv$|\1|p' "$t")
    [ -n "$ref" ] || die "$t: no '# reference:' line"
    ref=$(basename "$ref")
    case " $refs " in *" $ref "*) keepref= ;; *) keepref=1; refs="$refs $ref" ;; esac
    grep -v '^#' "$t" | awk -F'\t' -v OFS='\t' -v scene="$scene" -v t="$t" -v ref="$ref" -v keepref="$keepref" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
                  if (!("mu" in c) || !("p_target" in c) || !("n_pairs" in c) || !("n_real" in c) || !("cpu_s" in c)) bad = "no mu, p_target, n_pairs, n_real or cpu_s column"
                  for (i = 1; i <= NF; i++) if ($i ~ /^d(d|z|n_m|phi_pR)/ && $i !~ /_se$/) dcols[++nd] = i
                  next }
        { key = $c["mu"] SUBSEP $c["p_target"]; n[key]++
          isref = ($c["n_pairs"] == $c["n_real"])
          for (k = 1; k <= nd; k++) if ($dcols[k] + 0 != 0) isref = 0
          if (isref && !(key in refseen)) { refseen[key] = 1; refcpu[key] = $c["cpu_s"]; refrow[key] = $0; next }
          row[key] = $0; order[++m] = key }
        END { if (bad != "") { print t ": " bad > "/dev/stderr"; exit 3 }
              for (key in n) if (n[key] != 2 || !(key in refseen) || !(key in row)) {
                  print t ": a point without exactly one reference row and one variant row" > "/dev/stderr"; exit 3 }
              for (k = 1; keepref && k <= m; k++) print ref, refrow[order[k]], refcpu[order[k]], 1
              for (k = 1; k <= m; k++) { key = order[k]; split(row[key], f, "\t")
                  ratio = (refcpu[key] + 0 > 0 && f[c["cpu_s"]] != "nan") ? sprintf("%.6g", f[c["cpu_s"]] / refcpu[key]) : "nan"
                  print scene, row[key], refcpu[key], ratio } }' >> "$out.tmp" || die "$t: not a table of one variant against its reference"
done
mv "$out.tmp" "$out"
