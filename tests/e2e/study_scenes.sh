#!/usr/bin/env bash
# study_scenes.sh — every row of the study tables measures what its scene
# says it changes.  For each study variant and its reference (make
# study-pairs, pipeline/cost.mk: the cost_* levels and their series'
# reference, the damping_* variants and damping_default) and for every
# (mu, p) of the variant's grid, the physics `jam_scene stamp` resolves for
# the variant must differ from the reference's at the same point in some
# parameter that changes the packing.  Not counted as a difference:
#   max_steps        the cap: a packing that reaches it is dropped from the
#                    means, so it never changes a number in a table
#   damp_switch_ke   when damp_initial = damp_final: the switch then goes
#                    from one drag to the same drag
# (damping_late once set only damp_switch_ke, with the default 0.1 -> 0.1
# drags, and measured the default.)  Each variant's scene file must also
# say, in its header comment, what it changes against its reference (a line
# "Changes against ..." naming the reference or "the default scene").
# The rule is first shown to catch that defect on synthetic scenes.
set -u
BUILD=${BUILD:-build}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
SC=$root/$BUILD/bin/jam_scene
. "$here/lib/check.sh"
workdir study_scenes
[ -x "$SC" ] || { echo "study_scenes.sh: $SC missing (make BUILD=$BUILD tools)"; exit 1; }

# grid SCENE: "MU P" lines, the point texts as the scene writes them
grid() {
    "$SC" grid "$1" | awk '/^SCENE_MUS :=/ { n = split($0, m, " ") } /^SCENE_PS :=/ { q = split($0, p, " ") }
        END { for (i = 3; i <= n; i++) for (j = 3; j <= q; j++) print m[i], p[j] }'
}
# text SCENE KIND VALUE: the text under which SCENE's grid lists the value
# (mu_list or p_list; "1e3" and "1000" are one point), empty if not there
text() {
    "$SC" grid "$1" | awk -v k="$2" -v v="$3" '$1 == k { for (i = 3; i <= NF; i++) if ($i + 0 == v + 0) { print $i; exit } }'
}
# effective STAMP: the stamp less what cannot change a kept packing (above)
effective() {
    awk -F' = ' '{ v[$1] = $2; k[++n] = $1 }
        END { for (i = 1; i <= n; i++) {
                  if (k[i] == "max_steps") continue
                  if (k[i] == "damp_switch_ke" && v["damp_initial"] + 0 == v["damp_final"] + 0) continue
                  print k[i] " = " v[k[i]] } }' "$1"
}
# same_physics VARIANT REF: prints "mu p" for each point of VARIANT whose
# effective physics equals REF's; "mu p: not in REF" where REF lacks it
same_physics() {
    local mu p rmu rp
    grid "$1" | while read -r mu p; do
        rmu=$(text "$2" SCENE_MUS "$mu") rp=$(text "$2" SCENE_PS "$p")
        if [ -z "$rmu" ] || [ -z "$rp" ]; then echo "$mu $p: not in $(basename "$2")"; continue; fi
        "$SC" stamp "$1" "$mu" "$p" > "$tmp/v.txt" && "$SC" stamp "$2" "$rmu" "$rp" > "$tmp/r.txt" \
            || { echo "$mu $p: jam_scene stamp failed"; continue; }
        cmp -s <(effective "$tmp/v.txt") <(effective "$tmp/r.txt") && echo "$mu $p"
    done
}

# ---- the rule on synthetic scenes ------------------------------------------
printf '%s\n' "n = 500" "p_list = 2e-5" "mu_list = 0.01 1e3" "realizations = 3" > "$tmp/ref.scene"
{ cat "$tmp/ref.scene"; echo "damp_switch_ke = 1e-4"; } > "$tmp/switch_only.scene"
{ cat "$tmp/ref.scene"; echo "max_steps = 3000000"; } > "$tmp/cap_only.scene"
{ cat "$tmp/ref.scene"; echo "damp_initial = 0.01"; echo "damp_switch_ke = 1e-4"; } > "$tmp/late.scene"
printf '%s\n' "n = 500" "p_list = 2e-5" "mu_list = 1000" "realizations = 3" "damp_final = 0.3" > "$tmp/other_text.scene"
[ "$(same_physics "$tmp/switch_only.scene" "$tmp/ref.scene" | wc -l)" = 2 ] \
    && ok "rule: a switch between equal drags is no change (the old damping_late)" \
    || bad "rule: damp_switch_ke alone with damp_initial = damp_final not caught"
[ "$(same_physics "$tmp/cap_only.scene" "$tmp/ref.scene" | wc -l)" = 2 ] \
    && ok "rule: a different cap alone is no change" || bad "rule: max_steps alone not caught"
[ -z "$(same_physics "$tmp/late.scene" "$tmp/ref.scene")" ] \
    && ok "rule: damp_initial 0.01 with a late switch is a change" || bad "rule: a real change flagged"
[ -z "$(same_physics "$tmp/other_text.scene" "$tmp/ref.scene")" ] \
    && ok "rule: the reference's 1e3 is the variant's 1000" || bad "rule: 1e3 vs 1000 not matched"

# ---- the study scenes --------------------------------------------------------
pairs=$(env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C "$root" -s --no-print-directory BUILD="$BUILD" \
        study-pairs 2>/dev/null | tail -n 1)
npairs=$(wc -w <<< "$pairs")
[ "$npairs" -ge 9 ] && ok "make study-pairs lists $npairs variant:reference pairs" \
    || bad "make study-pairs: '$pairs' (want the 4 cost and 5 damping pairs at least)"
for pr in $pairs; do
    v=${pr%%:*} r=${pr#*:}
    vf=$root/pipeline/scenes/$v.scene rf=$root/pipeline/scenes/$r.scene
    same=$(same_physics "$vf" "$rf")
    [ -z "$same" ] && ok "$v differs from $r at every point" \
        || bad "$v: effective parameters equal to $r's (or not comparable) at: $(tr '\n' ';' <<< "$same")"
    if grep -q '^#.*Changes against' "$vf" && sed -n '/^[^#]/q;p' "$vf" | grep -q -e "$r" -e 'the default scene'; then
        ok "$v says in its header what it changes against $r"
    else bad "$v.scene: no header line 'Changes against ...' naming $r"; fi
done

finish study_scenes.sh
