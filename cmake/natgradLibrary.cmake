# natgrad_library(<name> ROOT <include root> SOURCES … [HEADERS <pattern>…] [EXCEPT <header>…]
#                 [PUBLIC …] [PRIVATE …])
# One library target natgrad_<name>, exported as natgrad::<name>, whose headers are included as
# "natgrad/<layer>/…" from ROOT. Its public headers, the file set HEADERS that is installed, are
# those matching HEADERS (globs relative to ROOT; by default natgrad/<name>/*.h) less EXCEPT
# (relative to ROOT): the private ones, or a sibling target's. Its link line is the layering: a
# layer can include only the headers of the layers it links (scripts/check_layering.sh holds
# the table the tests enforce).
function(natgrad_library name)
  cmake_parse_arguments(ARG "" "ROOT" "SOURCES;HEADERS;EXCEPT;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_HEADERS)
    set(ARG_HEADERS "natgrad/${name}/*.h")
  endif()
  set(headers)
  foreach(pattern IN LISTS ARG_HEADERS)
    file(GLOB matched CONFIGURE_DEPENDS RELATIVE "${ARG_ROOT}" "${ARG_ROOT}/${pattern}")
    list(APPEND headers ${matched})
  endforeach()
  if(ARG_EXCEPT)
    list(REMOVE_ITEM headers ${ARG_EXCEPT})
  endif()
  list(TRANSFORM headers PREPEND "${ARG_ROOT}/")
  add_library(natgrad_${name} ${ARG_SOURCES})
  add_library(natgrad::${name} ALIAS natgrad_${name})
  target_sources(natgrad_${name} PUBLIC FILE_SET HEADERS BASE_DIRS "${ARG_ROOT}" FILES ${headers})
  # Position-independent: the static layers link into shared objects too (the Python module).
  set_target_properties(natgrad_${name} PROPERTIES EXPORT_NAME ${name}
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_features(natgrad_${name} PUBLIC cxx_std_20)
  target_include_directories(natgrad_${name} PUBLIC
    "$<BUILD_INTERFACE:${ARG_ROOT}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(natgrad_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} natgrad_warnings)
endfunction()
