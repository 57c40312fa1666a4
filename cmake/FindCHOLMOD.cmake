# Finds SuiteSparse's CHOLMOD and defines SuiteSparse::CHOLMOD.
include("${CMAKE_CURRENT_LIST_DIR}/natgradSuiteSparseComponent.cmake")
natgrad_find_suitesparse_component(CHOLMOD cholmod.h cholmod suitesparseconfig)
