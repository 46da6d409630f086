#!/usr/bin/env bash
# points_docs.sh SCENE|TABLE.tsv [COL=VALUE...] COL... — rows of a published
# scene's points table (results/SCENE/points.tsv, docs/FORMATS.md section 4),
# or of another published table named by its path (a first argument ending
# in .tsv, e.g. results/branches_paper/branches.tsv), as a Markdown table,
# a renderer of `make docs` (pipeline/docs.mk): the rows whose every
# COL=VALUE holds (compared as numbers), in the table's order, with the
# named columns; a column with a COL_se column beside it is shown
# as "x ± se" (g4pm of pipeline/docs_fmt.awk, as in verify_compare.sh).
# Run from the repository root.
# Exit: 0 ok, 2 usage (or no such table), 3 a column missing or no row
# matching (named); nothing is printed then.
set -euo pipefail
usage() { echo "usage: points_docs.sh SCENE|TABLE.tsv [COL=VALUE...] COL..." >&2; exit 2; }
[ $# -ge 2 ] || usage
case $1 in
    *.tsv) table=$1 ;;
    *)     table=results/$1/points.tsv ;;
esac
shift
[ -r "$table" ] || { echo "points_docs.sh: $table: cannot read" >&2; exit 2; }
filters= cols=
for a in "$@"; do
    case $a in
        *=*) filters="$filters $a" ;;
        *)   cols="$cols $a" ;;
    esac
done
[ -n "$cols" ] || usage
awk -F'\t' -v filters="$filters" -v cols="$cols" -v table="$table" \
    -f "$(dirname "$0")/docs_fmt.awk" -f /dev/fd/3 "$table" 3<<'AWK'
function fail(msg) { print "points_docs.sh: " table ": " msg > "/dev/stderr"; bad = 1; exit 3 }
function cell(name, x) {
    x = $c[name]
    if ((name "_se") in c && x != "nan" && $c[name "_se"] != "nan") return g4pm(x, $c[name "_se"])
    return x == "nan" ? "nan" : sprintf("%.4g", x)
}
/^#/ { next }
!h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1
     nf = split(filters, fl, " "); nc = split(cols, cl, " ")
     for (k = 1; k <= nf; k++) { n = index(fl[k], "="); fk[k] = substr(fl[k], 1, n - 1); fv[k] = substr(fl[k], n + 1)
                                 if (!(fk[k] in c)) fail("no column " fk[k]) }
     for (k = 1; k <= nc; k++) if (!(cl[k] in c)) fail("no column " cl[k])
     out = "|"; for (k = 1; k <= nc; k++) out = out " " cl[k] " |"
     out = out "\n|"; for (k = 1; k <= nc; k++) out = out "---|"
     out = out "\n"
     next }
{ for (k = 1; k <= nf; k++) if ($c[fk[k]] + 0 != fv[k] + 0) next
  rows++
  out = out "|"; for (k = 1; k <= nc; k++) out = out " " cell(cl[k]) " |"
  out = out "\n" }
END { if (bad) exit 3
      if (!rows) fail("no row with" filters)
      printf "%s", out }
AWK
