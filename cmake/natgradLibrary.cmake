# natgrad_library(<layer> ROOT <include root> SOURCES … [PUBLIC …] [PRIVATE …])
# One layer of the library: the target natgrad_<layer>, exported as natgrad::<layer>, whose
# headers are included as "natgrad/<layer>/…" from ROOT. Its link line is the layering: a
# layer can include only the headers of the layers it links (scripts/check_layering.sh holds
# the table the tests enforce).
function(natgrad_library layer)
  cmake_parse_arguments(ARG "" "ROOT" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(natgrad_${layer} ${ARG_SOURCES})
  add_library(natgrad::${layer} ALIAS natgrad_${layer})
  # Position-independent: the static layers link into shared objects too (the Python module).
  set_target_properties(natgrad_${layer} PROPERTIES EXPORT_NAME ${layer}
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_features(natgrad_${layer} PUBLIC cxx_std_20)
  target_include_directories(natgrad_${layer} PUBLIC
    "$<BUILD_INTERFACE:${ARG_ROOT}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_link_libraries(natgrad_${layer} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} natgrad_warnings)
endfunction()
