#!/usr/bin/env bash
# Every C++ file of the tree is formatted by the repository's .clang-format (Google style with
# the house's include blocks). Lists the files that are not, and exits 1 if there is one.
#   scripts/check_format.sh [ROOT]        fix with: clang-format -i FILE
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
unformatted=0
while IFS= read -r -d '' file; do
  if ! clang-format --dry-run --Werror "$file" >/dev/null 2>&1; then
    echo "$file: not formatted by .clang-format" >&2
    unformatted=$((unformatted + 1))
  fi
done < <(find src reference verify properties bench docs/examples \
              \( -name '*.h' -o -name '*.cc' \) -type f -print0 | sort -z)
if ((unformatted > 0)); then
  echo "check_format: $unformatted file(s) to format ($(clang-format --version))" >&2
  exit 1
fi
echo "check_format: every C++ file formatted ($(clang-format --version | head -1))"
