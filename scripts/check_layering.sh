#!/usr/bin/env bash
# natgrad's layering, enforced on the sources: each include path of cmake/layers.txt lives in
# one folder, and a layer's files include only the layers its row allows (the build checks the
# same rows against the link lines: cmake/natgradLibrary.cmake). Prints every include that runs
# up or sideways, as file:line, and exits 1 if there is one.
#   scripts/check_layering.sh [ROOT]    (ROOT: the repository, by default this script's)
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
table="$root/cmake/layers.txt"
[[ -f $table ]] || { echo "check_layering: no layer table $table" >&2; exit 2; }

# include path | folder | the layers it may include (besides itself), one entry a row
layers=()
while read -r path folder allowed; do
  [[ -z $path || $path == \#* ]] && continue
  [[ $allowed == - ]] && allowed=""
  layers+=("$path|$folder|$allowed")
done <"$table"

violations=0
known=" "
for entry in "${layers[@]}"; do known+="${entry%%|*} "; done
for entry in "${layers[@]}"; do
  IFS='|' read -r path folder allowed <<<"$entry"
  layer=${path##*/}
  [[ -d "$root/$folder" ]] || { echo "check_layering: no folder $folder for $path/" >&2; exit 2; }
  while IFS=: read -r file line text; do
    IFS=/ read -r top layer_name _ <<<"${text#*\"}"
    included=$top/$layer_name
    [[ "$included" == "$path" ]] && continue
    if [[ "$known" != *" $included "* ]]; then
      echo "$file:$line: $included/ is no layer of natgrad ($table)" >&2
      violations=$((violations + 1))
    elif [[ " $allowed " != *" ${included##*/} "* ]]; then
      echo "$file:$line: layer '$layer' may not include $included/ (it may include:" \
           "${allowed:-nothing but itself})" >&2
      violations=$((violations + 1))
    fi
  done < <(cd "$root" && grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(natgrad|app)/' \
                           --include='*.h' --include='*.cc' --include='*.in' "$folder" || true)
done
# Each include path in exactly one folder: no natgrad/<layer>/ or app/<layer>/ folder but its own.
while read -r dir; do
  name=${dir#"${dir%/*/*}/"}
  for entry in "${layers[@]}"; do
    IFS='|' read -r path folder _ <<<"$entry"
    if [[ "$name" == "$path" && "$dir" != "$folder" ]]; then
      echo "$dir: a second folder for $path/ (its folder is $folder)" >&2
      violations=$((violations + 1))
    fi
  done
done < <(cd "$root" && find src reference verify -type d -regex '.*/\(natgrad\|app\)/[a-z_]*' | sort)
if ((violations > 0)); then
  echo "check_layering: $violations violation(s) of the layering" >&2
  exit 1
fi
echo "check_layering: ${#layers[@]} layers, every include runs down"
