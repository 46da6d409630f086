#!/bin/bash
# ledger_append.sh BIN LEDGER_DIR SCENE SIMULATOR OUT EVENTS CMD REL [--scatter]
# — `jam_ledger CMD` (append or check) for the packing REL (relative to the
# scene's folder OUT: points/mu_<mu>/p_<p>/rNN.h5) and its statistics
# next to it, with the checksums the ledger keeps computed as
# pipeline/packing_sums.sh computes them: the sha256 of the packing's
# jam_packing_content text, and of its point's stamp.txt (16 hex digits).
# Exit: that of jam_ledger (0 ok, 1 refused or differs, 3 bad input, ...).
set -euo pipefail
[ $# -ge 8 ] || { echo "usage: ledger_append.sh BIN LEDGER_DIR SCENE SIMULATOR OUT EVENTS CMD REL [--scatter]" >&2; exit 2; }
bin=$1 dir=$2 scene=$3 sim=$4 out=$5 events=$6 cmd=$7 rel=$8
shift 8
base=$out/${rel%.h5}
content=$("$bin/jam_packing_content" "$out/$rel" | sha256sum | cut -c1-64)
stamp=$(sha256sum < "$(dirname "$out/$rel")/stamp.txt" | cut -c1-16)
exec "$bin/jam_ledger" "$cmd" "$dir" --scene "$scene" --simulator "$sim" --path "$rel" \
  --stats "$base.stats.h5" --tsv "$base.stats.tsv" --packing "$out/$rel" \
  --content "$content" --stamp "$stamp" --events "$events" "$@"
