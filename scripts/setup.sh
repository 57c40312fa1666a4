#!/usr/bin/env bash
# Installs the Debian packages natgrad needs (scripts/install_packages.sh), configures natgrad
# in build/ with the compiler cache (scripts/compiler_cache.sh), builds it, and installs its
# Python package for Debian's python3 (`import natgrad`).
#   scripts/setup.sh [TARGET…]    only these targets (and what they need), without the install
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

"$repo/scripts/install_packages.sh"
source "$repo/scripts/compiler_cache.sh"
# A new build tree is a Ninja one: it compiles a target's objects while the libraries it links
# are still being built, where Make waits for them (an existing tree keeps its generator).
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}

# The Python module is built for Debian's interpreter, which sees the Debian packages above
# (NumPy, pytest, Hypothesis, PyTorch) whatever other python3 comes first on PATH.
cmake -S "$repo" -B "$repo/build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >&2
# Build progress goes to stderr so that stdout carries only the commands' results.
if (($#)); then
  cmake --build "$repo/build" --parallel "$(nproc)" --target "$@" >&2
  exit 0
fi
cmake --build "$repo/build" --parallel "$(nproc)" >&2
# `import natgrad` for /usr/bin/python3: the package goes to its site-packages under /usr/local.
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" cmake --install "$repo/build" --component python >&2
