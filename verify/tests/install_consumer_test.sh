#!/usr/bin/env bash
# Installs natgrad from the build tree into a temporary prefix, then configures, builds and
# runs docs/examples/consumer against it with find_package(natgrad REQUIRED).
set -euo pipefail
build_dir=$1
consumer_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$consumer_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer" | tee "$work/out.txt"
grep -q "J = 75.6525" "$work/out.txt"
