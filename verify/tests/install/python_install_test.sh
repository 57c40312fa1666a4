#!/usr/bin/env bash
# The Python package as `cmake --install` places it: the component `python` alone, installed
# under a fresh prefix, holds the package (extension, stubs, strategies) and nothing else of
# natgrad, and the interpreter imports it from there (not from the build tree) and computes.
#   python_install_test.sh BUILD_DIR PYTHON
set -euo pipefail
build_dir=$1
python=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --component python --prefix "$work/prefix" >/dev/null
site=$(find "$work/prefix" -type d -name natgrad -path "*-packages/natgrad")
for file in __init__.py strategies.py _natgrad.pyi py.typed; do
  [[ -f "$site/$file" ]] || { echo "python_install_test: $file not installed" >&2; exit 1; }
done
ls "$site"/_natgrad*.so >/dev/null
if find "$work/prefix" -type f | grep -vq -- "-packages/natgrad/"; then
  echo "python_install_test: the component installs more than the package" >&2
  exit 1
fi
cd "$work"
PYTHONPATH="$(dirname "$site")" PYTHONDONTWRITEBYTECODE=1 "$python" - "$site" <<'PY'
import os, sys
import natgrad
assert os.path.dirname(natgrad.__file__) == sys.argv[1], natgrad.__file__
ref = natgrad.DiscountedLqReference(natgrad.cart_pole(), natgrad.cart_pole_centre_policy())
assert abs(ref.J - 75.6525110792987) < 1e-9, ref.J
PY
