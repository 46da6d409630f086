#!/usr/bin/env bash
# install-deps.sh — install the Debian packages the project needs (only the
# missing ones).  Needs root (or sudo).  Used by the README and .ci/run.
set -euo pipefail
# (zlib1g-dev: jam_ledger compresses the Fig. 2a samples of its records)
pkgs=(build-essential pkg-config libhdf5-dev hdf5-tools libgsl-dev libcmocka-dev gnuplot-nox zlib1g-dev)
[ "${WITH_LAMMPS:-0}" = 1 ] && pkgs+=(lammps)
# WITH_SLURM=1: a SLURM controller, node daemon and clients, for SLURM=1 on
# this machine and the localhost cluster of the tests (pipeline/slurm-local.sh;
# the tests start their own daemons, on their own ports and slurm.conf)
[ "${WITH_SLURM:-0}" = 1 ] && pkgs+=(slurmctld slurmd slurm-client)
# HARDENING=1: what `make san-test valgrind-test fuzz` need
[ "${HARDENING:-0}" = 1 ] && pkgs+=(clang libclang-rt-14-dev valgrind)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
SUDO=; [ "$(id -u)" = 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
