# Sourced by the install tests that compile outside projects: sets `work`, this test's own
# directory under natgrad's build tree, emptied now and removed at exit. A fixed path inside
# the clone, not mktemp's: the compiler cache hashes paths inside the clone relative to it
# (scripts/compiler_cache.sh), so that a fresh clone's run hits what the last run compiled,
# where under /tmp every run's paths were new and every compile a miss.
#   source build_directory.sh BUILD_DIR TEST_NAME
work="$1/install-tests/$2"
rm -rf "$work"
mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
