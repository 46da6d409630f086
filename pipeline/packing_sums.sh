#!/bin/bash
# packing_sums.sh CONTENT_TOOL OUT PATH... — the checksum list of a scene's
# packings (pipeline/results.mk), one tab-separated row per packing:
#   content_sha256  file_sha256  code_version  path
# content: sha256 of jam_packing_content's canonical text (what the run
# produced); file: sha256 of the file's bytes; path: relative to OUT.
# PATH... may be @LIST (pipeline/path_list.sh).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: packing_sums.sh CONTENT_TOOL OUT PATH..." >&2; exit 2; }
tool=$1 out=$2
shift 2
. "$(dirname "$0")/path_list.sh"
expand_path_list "$@"
echo "# packings of $(basename "$out"): content sha256 (jam_packing_content), file sha256, code version, path"
printf '# content_sha256\tfile_sha256\tcode_version\tpath\n'
for rel in "${paths[@]}"; do
  content=$("$tool" "$out/$rel" | sha256sum | cut -d' ' -f1)
  file=$(sha256sum < "$out/$rel" | cut -d' ' -f1)
  version=$("$tool" --meta code_version "$out/$rel")
  printf '%s\t%s\t%s\t%s\n' "$content" "$file" "$version" "$rel"
done
