#!/usr/bin/env bash
# marginal.sh — `make marginal` (pipeline/marginal.mk) end to end on small
# copies of the marginal_* scenes (n, mu, p, realizations and the stopping
# hold replaced; each scene's own protocol keys stay): every variant's rows
# in marginal.tsv, and each row checked against numbers computed here from
# the scenes' realizations.tsv — the variant's mean d = z - 3 - n_m and the
# paired difference from its reference realization by realization (each
# reference's own rows once, with a difference of 0).  Then a
# second run does nothing, and marginal_table.sh refuses a table whose
# columns differ (exit 3, nothing written); make marginal-cone traces the
# contacts on the cone of both protocols, and make marginal-cone-small-mu
# those of the paper scene at mu = 1e-3 (a trace changes no packing); make
# marginal-size makes the size
# series alone: its pair rows, n_m per packing as realizations.tsv has it,
# the histograms and their docs table.  KEEP=DIR keeps the data.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
. "$here/lib/check.sh"
workdir marginal
W=${KEEP:-$tmp/w}
S=$tmp/scenes
mkdir -p "$W" "$S"

for f in "$root"/pipeline/scenes/marginal_*.scene; do
    sed -e 's/^n = .*/n = 48/' -e 's/^realizations = .*/realizations = 2/' \
        -e 's/^p_list = .*/p_list = 1e-3 3e-4 1e-4/' -e 's/^mu_list = .*/mu_list = 0.1/' "$f" > "$S/$(basename "$f")"
    echo "hold_steps = 500" >> "$S/$(basename "$f")"
done
mk() { env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -C "$root" BUILD="$BUILD" DATA="$W" MARGINAL_SCENE_DIR="$S" LEDGER_DIR= \
             MARGINAL_FIG_MUS=0.1 MARGINAL_FIG_PS="1e-3 1e-4" "$@"; }
if mk -j2 marginal > "$tmp/run.log" 2>&1; then ok "make marginal"; else bad "make marginal"; tail -20 "$tmp/run.log"; exit 1; fi
M=$W/marginal/marginal.tsv
variants="marginal_rescale0 marginal_dash marginal_accel marginal_dash_accel marginal_dragoff marginal_literal marginal_literal_z0p5 marginal_n1000_literal"
for f in marginal.pdf marginal.png; do
    [ -s "$W/marginal/$f" ] && ok "figure $f" || bad "no figure $f"
done
rows=$(grep -v '^#' "$M" | tail -n +2 | wc -l)
[ "$rows" -eq 30 ] && ok "marginal.tsv: 8 variants and 2 references x 3 points" || bad "marginal.tsv has $rows rows, not 30"
want=$(grep -h '^# code_version: ' "$W"/marginal/marginal_*.tsv | sort -u)
got=$(grep '^# code_version: ' "$M")
[ -n "$got" ] && [ "$got" = "$want" ] && ok "marginal.tsv carries its inputs' code versions ($got)" || bad "marginal.tsv code versions '$got', its inputs' '$want'"

# per_real SCENE: "mu p realization d" from its realizations.tsv
per_real() {
    grep -v '^#' "$W/$1/realizations.tsv" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["converged"] == 1 { printf "%s %s %s %.17g\n", $c["mu"] + 0, $c["p_target"] + 0, $c["realization"] + 0, $c["z"] - 3 - $c["n_m"] }'
}
for v in $variants marginal_default marginal_n1000_default; do
    ref=marginal_default
    case $v in marginal_n1000_*) ref=marginal_n1000_default ;; esac
    per_real "$v" > "$tmp/v"; per_real "$ref" > "$tmp/r"
    # expected: mean d of the variant, mean of the paired differences
    want=$(awk 'NR == FNR { r[$1 " " $2 " " $3] = $4; next }
                { k = $1 " " $2; s[k] += $4; n[k]++; if (($1 " " $2 " " $3) in r) { dd[k] += $4 - r[$1 " " $2 " " $3]; np[k]++ } }
                END { for (k in s) printf "%s %.10g %.10g\n", k, s[k] / n[k], dd[k] / np[k] }' "$tmp/r" "$tmp/v" | sort)
    got=$(grep -v '^#' "$M" | awk -F'\t' -v v="$v" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                $1 == v { printf "%s %s %.10g %.10g\n", $c["mu"] + 0, $c["p_target"] + 0, $c["d"], $c["dd"] }' | sort)
    if [ -n "$want" ] && [ "$want" = "$got" ]; then ok "$v: d and paired dd as computed from realizations.tsv"
    else bad "$v: marginal.tsv rows differ from realizations.tsv"; echo "want: $want"; echo "got:  $got"; fi
done

out=$(mk -j2 marginal 2>&1)
[ -z "$out" ] && ok "second run prints nothing" || { bad "second run did something"; echo "$out" | head; }

# make marginal-cone: a trace per protocol, its stages summarised; the literal
# protocol's run has the no-drag stage 3, the default's none
if mk marginal-cone MARGINAL_CONE_N=48 > "$tmp/cone.log" 2>&1; then ok "make marginal-cone"; else bad "make marginal-cone"; tail "$tmp/cone.log"; fi
C=$W/marginal/cone/cone.tsv
got=$(grep -v '^#' "$C" | awk -F'\t' 'NR > 1 { printf "%s:%s ", $1, $2 }')
case "$got" in "n48_default:1 n48_literal:1 n48_literal:3 ") ok "cone.tsv: default stage 1, literal stages 1 and 3" ;;
    *) bad "cone.tsv stages: $got" ;; esac
last=$(grep -v '^#' "$W/marginal/cone/n48_literal.cone.tsv" | tail -1 | cut -f3)
[ "$last" = 3 ] && ok "the literal run ends in stage 3" || bad "the literal run ends in stage $last"
# its columns: on_max (never below the stage's start or end), contacts at
# the stage's start and end (the trace's own first and last lines)
got=$(grep -v '^#' "$C" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    !(c["on_max"] && c["contacts_start"] && c["contacts_end"]) || $c["on_max"] < $c["on_start"] || $c["on_max"] < $c["on_end"] { print "bad: " $0 }')
want_end=$(grep -v '^#' "$W/marginal/cone/n48_literal.cone.tsv" | tail -1 | cut -f5)
got_end=$(grep -v '^#' "$C" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $1 == "n48_literal" && $2 == 3 { print $c["contacts_end"] }')
[ -z "$got" ] && [ -n "$want_end" ] && [ "$got_end" = "$want_end" ] && ok "cone.tsv: on_max at least the start and end, the contacts at the end the trace's last line ($got_end)" \
    || bad "cone.tsv on_max/contacts: $got; contacts_end $got_end, the trace's $want_end"

# make marginal-cone-small-mu: the paper scene (here with n = 48) at mu = 1e-3,
# traced; the traced packing is the untraced one, content for content
sed -e 's/^n = .*/n = 48/' "$root/pipeline/scenes/paper.scene" > "$S/paper48.scene"
echo "hold_steps = 500" >> "$S/paper48.scene"
if mk marginal-cone-small-mu CONE_SMALL_MU_SCENE="$S/paper48.scene" CONE_SMALL_MU_PS=1e-3 > "$tmp/cone_small.log" 2>&1
then ok "make marginal-cone-small-mu"; else bad "make marginal-cone-small-mu"; tail "$tmp/cone_small.log"; fi
got=$(grep -v '^#' "$W/marginal/cone_small_mu/cone.tsv" | awk -F'\t' 'NR > 1 { printf "%s:%s ", $1, $2 }')
case "$got" in "mu0.001_p1e-3:1 mu0.001_p1e-3:3 ") ok "cone_small_mu/cone.tsv: stages 1 and 3 of the literal protocol" ;;
    *) bad "cone_small_mu/cone.tsv stages: $got" ;; esac
want=$(grep -h '"code_version"' "$W/marginal/cone_small_mu/events.jsonl" | sed 's/.*"code_version":"\([^"]*\)".*/\1/' | sort -u)
got=$(sed -n 's/^# code_version: //p' "$W/marginal/cone_small_mu/cone.tsv")
[ -n "$got" ] && [ "$got" = "$want" ] && ok "cone_small_mu/cone.tsv names the traced run's code version ($got)" || bad "cone code version '$got', the run's '$want'"
"$BUILD/bin/jam_simulate" --scene "$S/paper48.scene" --mu 0.001 --p 1e-3 --realization 0 -o "$tmp/untraced.h5" --quiet > /dev/null 2>&1
a=$("$BUILD/bin/jam_packing_content" "$tmp/untraced.h5" | sha256sum)
b=$("$BUILD/bin/jam_packing_content" "$W/marginal/cone_small_mu/mu0.001_p1e-3.h5" | sha256sum)
[ -n "$a" ] && [ "$a" = "$b" ] && ok "a trace changes no packing (the same content traced and untraced)" || bad "traced packing differs: $a / $b"

# make marginal-size: the size scenes alone (here N = 48 copies), one row per
# packing with its n_m under both counts as realizations.tsv has them
if mk -j2 marginal-size > "$tmp/size.log" 2>&1; then ok "make marginal-size"; else bad "make marginal-size"; tail "$tmp/size.log"; fi
R=$W/marginal/marginal_size_realizations.tsv
size_scenes="marginal_n2000_default marginal_n2000_literal marginal_n4000_default marginal_n4000_literal"
want=$(for s in $size_scenes; do grep -v '^#' "$W/$s/realizations.tsv" | awk -F'\t' -v s=$s 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { print s, $c["p_target"] + 0, $c["realization"] + 0, $c["n_m_e1e-6"], $c["n_m_jump"], $c["z"] - 3 - $c["n_m_e1e-6"] }'; done)
got=$(grep -v '^#' "$R" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { print $c["scene"], $c["p_target"] + 0, $c["realization"] + 0, $c["n_m_e1e-6"], $c["n_m_jump"], $c["d_e1e-6"] + 0 }')
want=$(awk '{ printf "%s %s %s %s %s %.9g\n", $1, $2, $3, $4, $5, $6 }' <<< "$want")
got=$(awk '{ printf "%s %s %s %s %s %.9g\n", $1, $2, $3, $4, $5, $6 }' <<< "$got")
[ "$(wc -l <<< "$got")" -eq 24 ] && [ "$want" = "$got" ] && ok "marginal_size_realizations.tsv: the 24 packings' n_m and d as realizations.tsv has them" \
    || { bad "marginal_size_realizations.tsv differs from realizations.tsv"; diff <(echo "$want") <(echo "$got") | head -5; }
rows=$(grep -v '^#' "$W/marginal/marginal_size.tsv" | tail -n +2 | cut -f1 | sort | uniq -c | awk '{ printf "%s:%s ", $2, $1 }')
[ "$rows" = "$(for s in $size_scenes; do printf '%s:3 ' $s; done)" ] && ok "marginal_size.tsv: the 2 literal scenes and their references x 3 points" \
    || bad "marginal_size.tsv rows: $rows"
for f in marginal_size.pdf marginal_size.png; do [ -s "$W/marginal/$f" ] && ok "figure $f" || bad "no figure $f"; done
spread=$("$root/pipeline/marginal_docs.sh" spread "$R" | tail -n +3)
[ "$(wc -l <<< "$spread")" -eq 4 ] && grep -q '^| n2000_default | 48 | 6 | ' <<< "$spread" \
    && ok "marginal_docs.sh spread: a row per size scene" || { bad "marginal_docs.sh spread"; echo "$spread"; }
# marginal_docs.sh size over two tables: the size rows by protocol and N,
# a scene in both tables once, each d's change from the N before
h='scene\tN\tmu\tp_target\tn_real\tz\tz_se\tn_m\tn_m_se\td\td_se\td_jump\td_jump_se'
printf "# t\n$h\n"'marginal_n1000_default\t1000\t0.1\t2e-05\t8\t3.8\t0.01\t0.5\t0.02\t0.30\t0.03\t0.25\t0.01\n''marginal_n1000_default\t1000\t0.1\t5e-06\t8\t3.9\t0.01\t0.5\t0.02\t0.9\t0.03\t0.9\t0.01\n''marginal_default\t500\t0.1\t2e-05\t8\t3.9\t0.01\t0.5\t0.02\t0.9\t0.03\t0.9\t0.01\n' > "$tmp/s1.tsv"
printf "$h\n"'marginal_n2000_default\t2000\t0.1\t2e-05\t16\t3.8\t0.01\t0.45\t0.02\t0.34\t0.04\t0.26\t0.01\n''marginal_n1000_default\t1000\t0.1\t2e-05\t8\t3.8\t0.01\t0.5\t0.02\t0.30\t0.03\t0.25\t0.01\n''marginal_n2000_literal\t2000\t0.1\t2e-05\t16\t3.8\t0.01\t0\t0\t0.8\t0.01\t0.27\t0.01\n' > "$tmp/s2.tsv"
size=$("$root/pipeline/marginal_docs.sh" size "$tmp/s1.tsv" "$tmp/s2.tsv" | tail -n +3)
[ "$size" = "| default | 1000 | 8 | 3.800 ± 0.010 | 0.500 ± 0.020 | 0.300 ± 0.030 | — | 0.250 ± 0.010 | — |
| default | 2000 | 16 | 3.800 ± 0.010 | 0.450 ± 0.020 | 0.340 ± 0.040 | +0.040 ± 0.050 | 0.260 ± 0.010 | +0.010 ± 0.014 |
| literal | 2000 | 16 | 3.800 ± 0.010 | 0 | 0.800 ± 0.010 | — | 0.270 ± 0.010 | — |" ] \
    && ok "marginal_docs.sh size: by protocol and N, a scene once, changes in quadrature" || { bad "marginal_docs.sh size"; echo "$size"; }
out=$(mk -j2 marginal-size 2>&1)
[ -z "$out" ] && ok "marginal-size: a second run prints nothing" || { bad "marginal-size: second run did something"; echo "$out" | head; }

# a table with other columns is refused, nothing written
grep -v '^#' "$W/marginal/marginal_dash.tsv" | cut -f1-5 > "$tmp/cut.tsv"
"$root/pipeline/marginal_table.sh" "$tmp/out.tsv" "$W/marginal/marginal_dash.tsv" "$tmp/cut.tsv" 2> "$tmp/err"
rc=$?
[ $rc -eq 3 ] && [ ! -e "$tmp/out.tsv" ] && [ ! -e "$tmp/out.tsv.tmp" ] && grep -q "cut.tsv" "$tmp/err" \
    && ok "differing columns: exit 3 naming the table, nothing written" || bad "differing columns: rc $rc"
[ $fails -eq 0 ] && echo "marginal.sh: all passed" || finish marginal.sh
