#!/usr/bin/env bash
# Every C++ file of the tree is formatted by the repository's .clang-format (Google style with
# the house's include blocks). Lists the files that are not, and exits 1 if there is one.
#   scripts/check_format.sh [ROOT]        fix with: clang-format -i FILE
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
mapfile -d '' files < <(find src reference verify properties bench docs/examples \
                             \( -name '*.h' -o -name '*.cc' \) -type f -print0 | sort -z)
# One clang-format process for all files (one a file costs 0.1 s each in start-up alone); each
# violation is reported as FILE:LINE:COLUMN: error: code should be clang-formatted, followed by
# the line and a caret.
status=0
report=$(clang-format --dry-run --Werror "${files[@]}" 2>&1 >/dev/null) || status=$?
mapfile -t unformatted < <(grep -oE '^[^:]+:[0-9]+:[0-9]+: error: code should be clang-formatted' \
                             <<<"$report" | cut -d: -f1 | sort -u)
if ((status != 0 && ${#unformatted[@]} == 0)); then
  echo "check_format: clang-format failed (exit $status): $report" >&2
  exit 2
fi
for file in "${unformatted[@]}"; do echo "$file: not formatted by .clang-format" >&2; done
if ((${#unformatted[@]} > 0)); then
  echo "check_format: ${#unformatted[@]} file(s) to format ($(clang-format --version))" >&2
  exit 1
fi
echo "check_format: every C++ file formatted (${#files[@]} files, $(clang-format --version | head -1))"
