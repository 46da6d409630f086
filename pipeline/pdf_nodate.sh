#!/bin/bash
# pdf_nodate.sh PDF... — the figures' PDFs without the time they were drawn:
# cairo writes /CreationDate into each (and honours no SOURCE_DATE_EPOCH
# here), so the same tables would give other bytes on every run.  The date
# is replaced by the epoch in place, same length (the cross-reference
# offsets stay valid), atomically (sed -i writes a copy and renames it).
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: pdf_nodate.sh PDF..." >&2; exit 2; }
LC_ALL=C sed -i 's|/CreationDate (D:[0-9]\{14\}\([^)]*\))|/CreationDate (D:19700101000000\1)|' "$@"
