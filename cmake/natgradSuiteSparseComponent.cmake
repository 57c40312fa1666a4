# Shared by FindCHOLMOD.cmake and FindUMFPACK.cmake (Debian's libsuitesparse-dev ships no
# CMake package): finds one SuiteSparse library, its header and the libraries it needs, and
# defines the imported target SuiteSparse::<name>.
include(FindPackageHandleStandardArgs)

function(natgrad_find_suitesparse_component name header library)
  find_path(${name}_INCLUDE_DIR ${header} PATH_SUFFIXES suitesparse)
  find_library(${name}_LIBRARY ${library})
  set(required ${name}_LIBRARY ${name}_INCLUDE_DIR)
  set(dependencies)
  foreach(dependency IN LISTS ARGN)
    find_library(${name}_${dependency}_LIBRARY ${dependency})
    list(APPEND required ${name}_${dependency}_LIBRARY)
    list(APPEND dependencies "${${name}_${dependency}_LIBRARY}")
  endforeach()
  find_package_handle_standard_args(${name} REQUIRED_VARS ${required})
  set(${name}_FOUND ${${name}_FOUND} PARENT_SCOPE)
  if(${name}_FOUND AND NOT TARGET SuiteSparse::${name})
    add_library(SuiteSparse::${name} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${name} PROPERTIES
      IMPORTED_LOCATION "${${name}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${${name}_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${dependencies}")
  endif()
  mark_as_advanced(${required})
endfunction()
