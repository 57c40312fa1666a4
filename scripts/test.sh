#!/usr/bin/env bash
# The README's test command: set up, build, then the default (label `fast`) test run.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$repo/scripts/setup.sh"
source "$repo/scripts/compiler_cache.sh"  # the outside projects that the tests build
ctest --test-dir "$repo/build" --label-regex fast --output-on-failure --parallel "$(nproc)"
