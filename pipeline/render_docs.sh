#!/usr/bin/env bash
# render_docs.sh [--check] FILE.md... — the numbers of the docs from the
# committed results (`make docs`, pipeline/docs.mk), in the manner of
# Maneage's generated macros: every table a run produced sits between
#   <!-- make docs: pipeline/RENDERER.sh ARG... -->
#   ...the table...
#   <!-- end make docs -->
# and is the output of that command (run from the repository root, without
# a shell: words split on blanks; only pipeline/*.sh renderers, arguments of
# [A-Za-z0-9_./=+-] only, so a docs file cannot run arbitrary commands).
# The begin line is itself the provenance: it names the command and, through
# its arguments, the results/<study>/ table (whose PROVENANCE file names the
# run's command and commit).
#   default  rewrite each FILE whose blocks differ (temporary + rename);
#            prints "docs: FILE: N blocks rendered[, rewritten]"
#   --check  rewrite nothing; for each block that differs print
#            "FILE:LINE: stale: COMMAND (run: make docs)" and a diff; exit 1
# Exit: 0 ok, 1 stale (--check), 2 usage, 3 bad docs file (an unclosed or
# nested block, a command not allowed, a renderer that fails: named with
# FILE:LINE).
set -euo pipefail
check=0
[ "${1:-}" = "--check" ] && { check=1; shift; }
[ $# -ge 1 ] || { echo "usage: render_docs.sh [--check] FILE.md..." >&2; exit 2; }
begin_re='^<!-- make docs: (.*) -->$'
end_line='<!-- end make docs -->'
tmpd=$(mktemp -d)
trap 'rm -rf "$tmpd"' EXIT
die() { echo "render_docs.sh: $*" >&2; exit 3; }
stale=0
for f in "$@"; do
    [ -r "$f" ] || die "$f: cannot read"
    out=$tmpd/out.md
    : > "$out"
    in_block=0 nblocks=0 lineno=0 cmd= begin_at=0
    while IFS= read -r line || [ -n "$line" ]; do
        lineno=$((lineno + 1))
        if [ $in_block = 0 ]; then
            printf '%s\n' "$line" >> "$out"
            [ "$line" = "$end_line" ] && die "$f:$lineno: '$end_line' without a block"
            [[ $line =~ $begin_re ]] || continue
            cmd=${BASH_REMATCH[1]} begin_at=$lineno in_block=1
            [[ $cmd =~ ^pipeline/[A-Za-z0-9_]+\.sh(\ [A-Za-z0-9_./=+-]+)*$ ]] \
                || die "$f:$lineno: '$cmd': not an allowed renderer (pipeline/NAME.sh ARG...)"
            : > "$tmpd/old"
            continue
        fi
        [[ $line =~ $begin_re ]] && die "$f:$lineno: a block inside the block of line $begin_at"
        if [ "$line" != "$end_line" ]; then
            printf '%s\n' "$line" >> "$tmpd/old"
            continue
        fi
        # shellcheck disable=SC2086  # the words of the command, no shell
        read -r -a words <<< "$cmd"
        "${words[@]}" > "$tmpd/new" 2> "$tmpd/err" \
            || die "$f:$begin_at: '$cmd' failed: $(head -3 "$tmpd/err")"
        if ! cmp -s "$tmpd/old" "$tmpd/new"; then
            if [ $check = 1 ]; then
                echo "$f:$begin_at: stale: $cmd (run: make docs)"
                diff "$tmpd/old" "$tmpd/new" | head -20 || true
                stale=1
            fi
        fi
        cat "$tmpd/new" >> "$out"
        printf '%s\n' "$line" >> "$out"
        in_block=0 nblocks=$((nblocks + 1))
    done < "$f"
    [ $in_block = 0 ] || die "$f:$begin_at: block not closed by '$end_line'"
    [ $check = 1 ] && continue
    if cmp -s "$f" "$out"; then
        [ $nblocks = 0 ] || echo "docs: $f: $nblocks blocks rendered, unchanged"
    else
        cp -p "$f" "$f.tmp.$$" && cat "$out" > "$f.tmp.$$" && mv "$f.tmp.$$" "$f"
        echo "docs: $f: $nblocks blocks rendered, rewritten"
    fi
done
exit $stale
