#!/usr/bin/env bash
# Installs the Debian packages natgrad needs (scripts/install_packages.sh), then configures and
# builds natgrad in build/.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

"$repo/scripts/install_packages.sh"

cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release >&2
# Build progress goes to stderr so that stdout carries only the commands' results.
cmake --build "$repo/build" --parallel "$(nproc)" >&2
