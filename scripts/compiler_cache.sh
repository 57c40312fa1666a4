# Sourced by the set-up scripts: every compiler call of natgrad's builds, and of the outside
# projects its tests configure, goes through ccache, whose cache lives outside the clone
# (NATGRAD_CCACHE_DIR, by default /var/cache/natgrad/ccache), so that a fresh clone in another
# folder on the same machine hits what the last build compiled: paths under the clone are
# hashed relative to it (base_dir), the working directory is not hashed (hash_dir), and the
# compiler by its content. Without ccache on the machine the builds compile as usual.
if command -v ccache >/dev/null; then
  export CCACHE_DIR=${NATGRAD_CCACHE_DIR:-/var/cache/natgrad/ccache}
  if ! mkdir -p "$CCACHE_DIR" 2>/dev/null || [[ ! -w $CCACHE_DIR ]]; then
    CCACHE_DIR="${XDG_CACHE_HOME:-$HOME/.cache}/natgrad-ccache"
  fi
  CCACHE_BASEDIR=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  export CCACHE_BASEDIR CCACHE_NOHASHDIR=true CCACHE_COMPILERCHECK=content
  export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-8G}
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
