#!/usr/bin/env bash
# The README's main job: set up, build, then the closed-form reference of the paper's cart-pole.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$repo/scripts/setup.sh"
"$repo/build/natgrad" reference lq "$@"
