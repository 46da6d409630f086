#!/usr/bin/env bash
# sim_identity.sh — the simulator's identity and the layers' walls
# (pipeline/sim_identity.mk, pipeline/build.mk):
#  - SIM_HASH moves when a file of a layer the simulator sees (base, model,
#    sim, its contact pieces, jam_simulate.c) is edited or added, and does
#    not move when an analysis or study file, or another tool, is edited or
#    added: an analysis change never simulates a packing again;
#  - the compiler keeps the walls: a simulator file that includes an
#    analysis header, or a model file that includes a simulator header, does
#    not compile, while the same include from an analysis file does.
# Each case runs on its own copy of src/ and the two makefiles, so the
# repository is never touched.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib/check.sh"
scratch sim_identity
repo=$(cd "$here/../.." && pwd)

copy() {   # copy NAME: a fresh copy of what the identity is computed from
    rm -rf "$root/$1" && mkdir -p "$root/$1/pipeline" &&
    cp -R "$repo/src" "$root/$1/src" &&
    cp "$repo/pipeline/build.mk" "$repo/pipeline/sim_identity.mk" "$root/$1/pipeline/"
}
hash_of() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$root/$1" -f pipeline/build.mk -f pipeline/sim_identity.mk sim-hash; }

copy ref; ref=$(hash_of ref)
check "the identity of a copy is the repository's" \
  '[ -n "$ref" ] && [ "$ref" = "$(cd "$repo" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -f pipeline/build.mk -f pipeline/sim_identity.mk sim-hash)" ]'

moves() {   # moves EXPECT LABEL EDIT: EDIT run in a fresh copy; EXPECT is "moves" or "stays"
    copy case && (cd "$root/case" && eval "$3") || { check "$2: the edit" false; return; }
    local h; h=$(hash_of case)
    if [ "$1" = moves ]; then check "$2 moves the identity" '[ -n "$h" ] && [ "$h" != "$ref" ]'
    else check "$2 leaves the identity" '[ "$h" = "$ref" ]'; fi
}
moves stays "a comment in an analysis file"  'echo "/* x */" >> src/analysis/fits.c'
moves stays "a new analysis file"            'echo "int jam_new_quantity;" > src/analysis/new_quantity.c'
moves stays "a comment in a study file"      'echo "/* x */" >> src/studies/plan.c'
moves stays "an edit to another tool"        'echo "/* x */" >> src/tools/jam_extract.c'
moves moves "a comment in a simulator file"  'echo "/* x */" >> src/sim/neighbor.c'
moves moves "a new contact piece header"     'echo "/* x */" > src/sim/contact/new_piece.h'
moves moves "a comment in a base file"       'echo "/* x */" >> src/base/tsv.c'
moves moves "a comment in a model file"      'echo "/* x */" >> src/model/scene.h'
moves moves "an edit to jam_simulate.c"      'echo "/* x */" >> src/tools/jam_simulate.c'

# the walls: one object compiled by the layer's own rule
compiles() {   # compiles LAYER INCLUDE: a file of LAYER that includes INCLUDE
    copy wall && printf '#include "%s"\nint jam_wall_probe;\n' "$2" > "$root/wall/src/$1/wall_probe.c" &&
    env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$root/wall" -f pipeline/build.mk BUILD="$root/wall/build" \
        "$root/wall/build/obj/$1/wall_probe.o" > "$root/wall.log" 2>&1
}
check "a simulator file may not include an analysis header" '! compiles sim fits.h && grep -q "fits.h" "$root/wall.log"'
check "a model file may not include a simulator header"     '! compiles model sim.h'
check "the analysis may not include a study header"         '! compiles analysis ledger.h'
check "the analysis may include the model and base headers" 'compiles analysis packing.h && compiles analysis tsv.h'
check "a study file may include an analysis header"         'compiles studies fits.h'

finish sim_identity
