#!/usr/bin/env bash
# The library's layering, enforced: each include path natgrad/<layer>/ lives in one folder, and
# a layer may include only the layers below it (docs/architecture.md). Prints every include
# that runs up or sideways, as file:line, and exits 1 if there is one.
#   scripts/check_layering.sh [ROOT]    (ROOT: the repository, by default this script's)
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}

# layer | its folder | the layers it may include (besides itself)
layers=(
  "math|src/natgrad/math|"
  "mpi|src/natgrad/mpi|math"
  "petsc|src/natgrad/petsc|math"
  "model|src/natgrad/model|math"
  "rollout|src/natgrad/rollout|math model"
  "reference|reference/natgrad/reference|math model"
  "estimators|src/natgrad/estimators|math model rollout"
  "learners|src/natgrad/learners|math model rollout estimators reference"
  "io|src/natgrad/io|math model"
  "dmp|src/natgrad/dmp|math model rollout estimators reference"
  "arm|src/natgrad/arm|math model rollout estimators reference dmp"
  "verify|verify/natgrad/verify|math mpi model rollout estimators reference io dmp"
  "experiments|src/natgrad/experiments|math model rollout estimators reference learners io dmp arm"
  "report|src/natgrad/report|math model rollout estimators reference learners io dmp arm experiments verify"
)

violations=0
known=" "
for entry in "${layers[@]}"; do known+="${entry%%|*} "; done
for entry in "${layers[@]}"; do
  IFS='|' read -r layer folder allowed <<<"$entry"
  [[ -d "$root/$folder" ]] || { echo "check_layering: no folder $folder for layer $layer" >&2; exit 2; }
  while IFS=: read -r file line text; do
    included=${text#*\"natgrad/}
    included=${included%%/*}
    [[ "$included" == "$layer" ]] && continue
    if [[ "$known" != *" $included "* ]]; then
      echo "$file:$line: natgrad/$included/ is no layer of the library" >&2
      violations=$((violations + 1))
    elif [[ " $allowed " != *" $included "* ]]; then
      echo "$file:$line: layer '$layer' may not include natgrad/$included/ (it may include:" \
           "${allowed:-nothing but itself})" >&2
      violations=$((violations + 1))
    fi
  done < <(cd "$root" && grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"natgrad/' \
                           --include='*.h' --include='*.cc' --include='*.in' "$folder" || true)
done
# Each include path in exactly one folder: no natgrad/<layer>/ folder outside its own.
while read -r dir; do
  name=${dir##*/}
  for entry in "${layers[@]}"; do
    IFS='|' read -r layer folder _ <<<"$entry"
    if [[ "$name" == "$layer" && "$dir" != "$folder" ]]; then
      echo "$dir: a second folder for natgrad/$layer/ (its folder is $folder)" >&2
      violations=$((violations + 1))
    fi
  done
done < <(cd "$root" && find src reference verify -type d -regex '.*/natgrad/[a-z_]*' | sort)
if ((violations > 0)); then
  echo "check_layering: $violations violation(s) of the layering" >&2
  exit 1
fi
echo "check_layering: ${#layers[@]} layers, every include runs down"
