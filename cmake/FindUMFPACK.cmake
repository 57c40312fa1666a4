# Finds SuiteSparse's UMFPACK and defines SuiteSparse::UMFPACK.
include("${CMAKE_CURRENT_LIST_DIR}/natgradSuiteSparseComponent.cmake")
natgrad_find_suitesparse_component(UMFPACK umfpack.h umfpack amd suitesparseconfig)
