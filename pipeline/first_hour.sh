#!/usr/bin/env bash
# first_hour.sh BUILD DATA_SCENE — what a newcomer's first `make figures`
# needs besides CPU time (which the event log measures: results/<scene>/
# cost.tsv), as a table for `make docs` (pipeline/first_hour_docs.sh):
#   debian_packages, download_mb, installed_mb: what pipeline/install-deps.sh
#     installs on a minimal Debian 12, counted by `apt-get -s` (nothing is
#     installed, no root needed) against an empty dpkg status, as the
#     packages beyond those that the Priority-required and Essential
#     packages pull in by themselves (a debootstrap minbase system);
#     sizes from the archive's Size and Installed-Size fields
#   build_mb, data_mb: the disk of BUILD and of DATA_SCENE (e.g.
#     build/default) after `make -j2 figures`
# Needs apt-get and apt-cache with the package lists of the release
# (`apt-get update` once).  The package list is install-deps.sh's own (its
# default set: no LAMMPS, SLURM or hardening tools).
# Exit: 0 ok, 2 usage, 4 apt or a folder not usable.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: first_hour.sh BUILD DATA_SCENE" >&2; exit 2; }
build=$1 data=$2
for d in "$build" "$data"; do [ -d "$d" ] || { echo "first_hour.sh: $d: not a folder" >&2; exit 4; }; done
command -v apt-get > /dev/null || { echo "first_hour.sh: apt-get not found" >&2; exit 4; }
here=$(cd "$(dirname "$0")" && pwd)
# the default package list, read from install-deps.sh (one place says it)
read -r -a pkgs < <(sed -n 's/^pkgs=(\(.*\))$/\1/p' "$here/install-deps.sh")
[ ${#pkgs[@]} -gt 0 ] || { echo "first_hour.sh: no pkgs=(...) line in install-deps.sh" >&2; exit 4; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$tmp/status"
base=$(apt-cache dumpavail | awk 'BEGIN { RS = ""; FS = "\n" }
    { p = ""; keep = 0
      for (i = 1; i <= NF; i++) { if ($i ~ /^Package: /) p = substr($i, 10)
          if ($i ~ /^Priority: required$/ || $i ~ /^Essential: yes$/) keep = 1 }
      if (p != "" && keep) print p }' | sort -u)
[ -n "$base" ] || { echo "first_hour.sh: no package lists (run apt-get update)" >&2; exit 4; }
sim() {   # the packages apt would install on an empty system for "$@"
    # shellcheck disable=SC2086  # $base: one package a word
    apt-get -s -o Dir::State::status="$tmp/status" -o APT::Install-Recommends=0 install $base "$@" \
        2>/dev/null | awk '$1 == "Inst" { print $2 }' | sort -u
}
sim > "$tmp/base"
sim "${pkgs[@]}" > "$tmp/all"
comm -13 "$tmp/base" "$tmp/all" > "$tmp/extra"
[ -s "$tmp/extra" ] || { echo "first_hour.sh: apt-get -s planned nothing for ${pkgs[*]}" >&2; exit 4; }
# shellcheck disable=SC2046  # one package a word
apt-cache show --no-all-versions $(cat "$tmp/extra") 2>/dev/null | awk '
    /^Size:/ { s += $2 } /^Installed-Size:/ { i += $2 } END { printf "%.0f\t%.0f\n", s / 1e6, i / 1024 }' > "$tmp/sizes"
mb() { du -sk "$1" | awk '{ printf "%.0f", $1 / 1024 }'; }
echo "# tool: pipeline/first_hour.sh"
echo "# release: $(. /etc/os-release 2>/dev/null && echo "${PRETTY_NAME:-unknown}")"
echo "# packages: ${pkgs[*]} (install-deps.sh, --no-install-recommends)"
echo "# base: the $(wc -l < "$tmp/base") packages of the Priority-required and Essential set with their dependencies"
echo "# col value: see unit"
printf 'item\tvalue\tunit\n'
printf 'debian_packages\t%s\tpackages\n' "$(wc -l < "$tmp/extra")"
printf 'download_mb\t%s\tMB\n' "$(cut -f1 "$tmp/sizes")"
printf 'installed_mb\t%s\tMB\n' "$(cut -f2 "$tmp/sizes")"
printf 'build_mb\t%s\tMB\n' "$(mb "$build")"
printf 'data_mb\t%s\tMB\n' "$(mb "$data")"
