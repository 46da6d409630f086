#!/usr/bin/env bash
# point_stamps.sh JAM_SCENE SCENE_FILE GRID_MK POINTS_DIR
# Brings the stamp of every point of the grid GRID_MK up to date:
# POINTS_DIR/mu_<mu>/p_<p>/stamp.txt holds the physics of that point
# (`jam_scene stamp`) and is rewritten only when that changes.  A point's
# packings depend on its stamp, so an edit of the scene reruns exactly the
# points whose physics it changes.  The grid.mk rule of pipeline/scene.mk
# runs this whenever the scene or jam_scene changed, before Make looks at
# any packing (a stamp with a rule of its own, older than the scene but
# unchanged, would send Make back to its recipe on every run).
set -euo pipefail
jam_scene=$1 scene=$2 grid=$3 points=$4
mus=$(sed -n 's/^SCENE_MUS := //p' "$grid")
pressures=$(sed -n 's/^SCENE_PS := //p' "$grid")
for mu in $mus; do
  for p in $pressures; do
    stamp=$points/mu_$mu/p_$p/stamp.txt
    mkdir -p "$(dirname "$stamp")"
    "$jam_scene" stamp "$scene" "$mu" "$p" > "$stamp.tmp.$$"
    if cmp -s "$stamp.tmp.$$" "$stamp"; then rm "$stamp.tmp.$$"; else mv "$stamp.tmp.$$" "$stamp"; fi
  done
done
