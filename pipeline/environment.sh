#!/usr/bin/env bash
# environment.sh [--json] — what a result depends on besides its sources
# (same bytes need the same compiler, libm, HDF5 and GSL): the compiler and
# its version ($JAM_CC, the CC that pipeline/build.mk exports; default cc),
# the versions of HDF5 and GSL (pkg-config: those the tools are built
# against), gnuplot and glibc, the CPU model, and whether the work tree
# (outside results/, where results are published) has uncommitted changes,
# untracked files included (a new source is built too).  One "name: value"
# line each, or with --json one JSON object on one line (the "environment"
# record of the event log, pipeline/plan_run.sh).
#   environment.sh --tree     only the work tree: "clean", or "uncommitted
#                             changes (N paths: P ...)"; exit 0 clean, 1 not
#   environment.sh --publish  the head of a PROVENANCE file (make publish,
#                             pipeline/publish_results.sh, publish_study.sh):
#                             the commit, the work tree, the rest as above;
#                             a tree with uncommitted changes is refused
#                             (exit 1, said on stderr) unless ALLOW_DIRTY=1,
#                             and then marked so
# A version that cannot be found is "unknown".
# Exit: 0 (--tree: 0 clean, 1 not; --publish: 1 refused), 2 usage.
set -u
mode=text
case ${1:-} in
  --json) mode=json ;; --tree) mode=tree ;; --publish) mode=publish ;; '') ;;
  *) echo "usage: environment.sh [--json | --tree | --publish]" >&2; exit 2 ;;
esac
first() { local v; v=$("$@" 2>/dev/null | head -1) && [ -n "$v" ] && echo "$v" || echo unknown; }
tree_state() {
  local changed
  if ! changed=$(git status --porcelain -- ':/' ':(top,exclude)results' 2>/dev/null); then
    echo "unknown (not a git work tree)"; return 1
  fi
  [ -z "$changed" ] && { echo clean; return 0; }
  echo "uncommitted changes ($(wc -l <<< "$changed") paths: $(cut -c4- <<< "$changed" | head -3 | tr '\n' ' ')...)"
  return 1
}
if [ $mode = tree ]; then tree_state; exit; fi
tree=$(tree_state)
names=(compiler hdf5 gsl gnuplot glibc cpu tree)
values=("$(first "${JAM_CC:-cc}" --version)"
        "$(first pkg-config --modversion hdf5)"
        "$(first pkg-config --modversion gsl)"
        "$(first gnuplot --version | sed 's/^gnuplot //')"
        "$(first getconf GNU_LIBC_VERSION | sed 's/^glibc //')"
        "$(first sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo)"
        "$tree")
if [ $mode = publish ]; then
  if [ "$tree" != clean ]; then
    if [ "${ALLOW_DIRTY:-0}" != 1 ]; then
      echo "publish: refused: the work tree has $tree; commit first, or publish anyway with ALLOW_DIRTY=1 (PROVENANCE then says so)" >&2
      exit 1
    fi
    values[6]="$tree, published with ALLOW_DIRTY=1"
  fi
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)"
  names[6]="work tree"
  mode=text
fi
if [ $mode = text ]; then
  for i in "${!names[@]}"; do echo "${names[$i]}: ${values[$i]}"; done
  exit 0
fi
esc() { local s=${1//\\/\\\\}; s=${s//\"/\\\"}; printf '%s' "${s//$'\t'/ }"; }
out=
for i in "${!names[@]}"; do out+="${out:+,}\"${names[$i]}\":\"$(esc "${values[$i]}")\""; done
echo "{$out}"
