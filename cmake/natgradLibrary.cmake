# The layering (cmake/layers.txt, which scripts/check_layering.sh reads too): for each layer,
# NATGRAD_LAYER_ALLOWS_<layer> lists the layers it may include, and so link.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/layers.txt" natgrad_layer_rows REGEX "^[a-z]")
foreach(natgrad_row IN LISTS natgrad_layer_rows)
  string(REGEX REPLACE " +" ";" natgrad_fields "${natgrad_row}")
  list(GET natgrad_fields 0 natgrad_path)
  get_filename_component(natgrad_layer "${natgrad_path}" NAME)
  list(SUBLIST natgrad_fields 2 -1 NATGRAD_LAYER_ALLOWS_${natgrad_layer})
  list(REMOVE_ITEM NATGRAD_LAYER_ALLOWS_${natgrad_layer} "-")
endforeach()

# natgrad_check_links(<target> <layer> <library>…): a fatal error, naming the row, for a natgrad
# layer among <library>… that <layer> may not include (natgrad::core is checked as its members).
function(natgrad_check_links target layer)
  foreach(library IN LISTS ARGN)
    if(library STREQUAL "natgrad::core")
      get_target_property(members natgrad_core INTERFACE_LINK_LIBRARIES)
      natgrad_check_links(${target} ${layer} ${members})
      continue()
    elseif(library MATCHES "^natgrad::([a-z]+)")
      set(linked ${CMAKE_MATCH_1})
    elseif(library MATCHES "^natgrad_app_([a-z]+)$")
      set(linked ${CMAKE_MATCH_1})
    else()
      continue()
    endif()
    foreach(other IN LISTS linked)
      if(NOT other STREQUAL layer AND NOT other IN_LIST NATGRAD_LAYER_ALLOWS_${layer})
        message(FATAL_ERROR "${target} may not link ${library}: cmake/layers.txt lets layer "
                "'${layer}' include only: ${NATGRAD_LAYER_ALLOWS_${layer}}")
      endif()
    endforeach()
  endforeach()
endfunction()

# natgrad_library(<name> ROOT <include root> SOURCES … [HEADERS <pattern>…] [EXCEPT <header>…]
#                 [PUBLIC …] [PRIVATE …])
# One library target natgrad_<name>, exported as natgrad::<name>, whose headers are included as
# "natgrad/<layer>/…" from ROOT. Its public headers, the file set HEADERS that is installed, are
# those matching HEADERS (globs relative to ROOT; by default natgrad/<name>/*.h) less EXCEPT
# (relative to ROOT): the private ones, or a sibling target's. The target belongs to the layer
# named before any "_" of <name> (verify_reaching: verify), and may link only the layers its row of
# cmake/layers.txt allows; as each layer has an include root of its own, a layer's code can
# include only the headers of the layers it links.
function(natgrad_library name)
  cmake_parse_arguments(ARG "" "ROOT" "SOURCES;HEADERS;EXCEPT;PUBLIC;PRIVATE" ${ARGN})
  string(REGEX REPLACE "_.*" "" layer "${name}")
  natgrad_check_links(natgrad_${name} ${layer} ${ARG_PUBLIC} ${ARG_PRIVATE})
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

# natgrad_app_library(<name> SOURCES … [PUBLIC …] [PRIVATE …])
# One part of natgrad's applications (src/app/<name>/, namespace natgrad::app): the target
# natgrad_app_<name>, whose headers are included as "app/<name>/…" from src/. Installed by
# none, named by no installed target; only the natgrad program is installed.
function(natgrad_app_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  natgrad_check_links(natgrad_app_${name} ${name} ${ARG_PUBLIC} ${ARG_PRIVATE})
  add_library(natgrad_app_${name} ${ARG_SOURCES})
  set_target_properties(natgrad_app_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(natgrad_app_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(natgrad_app_${name} PUBLIC ${ARG_PUBLIC}
                        PRIVATE ${ARG_PRIVATE} natgrad_warnings)
endfunction()
