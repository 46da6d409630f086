#!/bin/bash
# check_results.sh CONTENT_TOOL SUMS OUT PATH... — compare the packings PATH
# (relative to OUT) with the published checksum list SUMS
# (pipeline/packing_sums.sh).  Their content must be the published one;
# their file bytes too where the code version is the published one (other
# code writes another version string into the file, and may name its kernel
# otherwise).  Prints one line per kind of outcome and names the first
# packing that differs.  PATH... may be @LIST (pipeline/path_list.sh).  Exit: 0 all the same, 1 a packing differs, 2 usage,
# 3 a PATH the list does not have.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: check_results.sh CONTENT_TOOL SUMS OUT PATH..." >&2; exit 2; }
tool=$1 sums=$2 out=$3
shift 3
. "$(dirname "$0")/path_list.sh"
expand_path_list "$@"
declare -A want_content want_file want_version
while IFS=$'\t' read -r c f v rel; do
  [[ $c == \#* ]] && continue
  want_content[$rel]=$c want_file[$rel]=$f want_version[$rel]=$v
done < "$sums"
same=0 differ=0 bytes_same=0 bytes_other_code=0 first=""
for rel in "${paths[@]}"; do
  [ -n "${want_content[$rel]+x}" ] || { echo "check-results: $rel is not in $sums" >&2; exit 3; }
  content=$("$tool" "$out/$rel" | sha256sum | cut -d' ' -f1)
  if [ "$content" != "${want_content[$rel]}" ]; then
    differ=$((differ + 1)); [ -n "$first" ] || first="$rel (content)"
    continue
  fi
  version=$("$tool" --meta code_version "$out/$rel")
  if [ "$version" != "${want_version[$rel]}" ]; then
    same=$((same + 1)); bytes_other_code=$((bytes_other_code + 1))
  elif [ "$(sha256sum < "$out/$rel" | cut -d' ' -f1)" = "${want_file[$rel]}" ]; then
    same=$((same + 1)); bytes_same=$((bytes_same + 1))
  else
    differ=$((differ + 1)); [ -n "$first" ] || first="$rel (file bytes, same code version $version)"
  fi
done
echo "check-results: ${#paths[@]} packings against $sums: $same the same ($bytes_same byte for byte," \
     "$bytes_other_code by content, made by other code), $differ differ"
if [ "$differ" -gt 0 ]; then
  echo "check-results: first packing that differs: $first" >&2
  exit 1
fi
