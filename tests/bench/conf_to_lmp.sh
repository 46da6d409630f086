#!/bin/bash
# conf_to_lmp.sh CONF.txt CONF.vel > CONF.lmp — the LAMMPS read_data file of a
# bench state (atom_style sphere, density 1: "id type diameter density x y z",
# then "Velocities"), made from the two text files the repository keeps.
# Positions and velocities are copied as written (17 significant digits) and
# the diameter is 2r printed with %.17g, so the result has the bytes that
# gen_packing.py writes for its own .lmp: the states are stored once, in the
# form our simulator reads, and LAMMPS gets exactly the same system.
set -eu -o pipefail
[ $# -eq 2 ] || { echo "usage: conf_to_lmp.sh CONF.txt CONF.vel > CONF.lmp" >&2; exit 2; }
for f in "$1" "$2"; do
    [ -r "$f" ] || { echo "conf_to_lmp.sh: cannot read $f" >&2; exit 4; }
done
awk '
FNR == 1 { file++ }
file == 1 && /^# gen_packing.py/ {
    for (k = 1; k <= NF; k++) {
        if ($k ~ /^phi=/) phi = substr($k, 5)
        if ($k ~ /^seed=/) seed = substr($k, 6)
    }
}
file == 1 && /^#.* L = / { L = $NF }
file == 1 && !/^#/ && NF { n++; x[n] = $1; y[n] = $2; r[n] = $3 }
file == 2 && !/^#/ && NF { m++; vx[m] = $1; vy[m] = $2 }
END {
    if (n == 0 || L == "") { print "conf_to_lmp.sh: no grains or no \"L = \" header" > "/dev/stderr"; exit 3 }
    if (m != n) { printf "conf_to_lmp.sh: %d velocities for %d grains\n", m, n > "/dev/stderr"; exit 3 }
    printf "LAMMPS data file: gen_packing.py N=%d phi=%s seed=%s\n\n", n, phi, seed
    printf "%d atoms\n1 atom types\n\n", n
    printf "0 %s xlo xhi\n0 %s ylo yhi\n-0.5 0.5 zlo zhi\n\n", L, L
    printf "Atoms # sphere\n\n"
    for (k = 1; k <= n; k++) printf "%d 1 %.17g 1 %s %s 0\n", k, 2 * r[k], x[k], y[k]
    printf "\nVelocities\n\n"
    for (k = 1; k <= n; k++) printf "%d %s %s 0 0 0 0\n", k, vx[k], vy[k]
}' "$1" "$2"
