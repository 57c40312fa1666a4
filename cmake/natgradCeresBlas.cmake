# Debian's Ceres exports ATLAS's libf77blas and libatlas in its link interface. Placed before
# the generic libblas on a link line, they would serve LAPACK's BLAS calls in natgrad's own
# code (the Riccati solve's dgges) with another BLAS than the system's, and which one wins
# would depend on the order of the link line (K* moved by 2.6e-13 relative between two such
# orders). libceres.so links its own BLAS, so they are dropped from the interface: natgrad and
# the programs built on it use the system's BLAS alone. Included after find_package(Ceres), by
# the build and by the installed natgradConfig.cmake.
get_target_property(NATGRAD_CERES_LINKS Ceres::ceres INTERFACE_LINK_LIBRARIES)
list(FILTER NATGRAD_CERES_LINKS EXCLUDE REGEX "/lib(f77blas|atlas)\\.so")
set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${NATGRAD_CERES_LINKS}")
