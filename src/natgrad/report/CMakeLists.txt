add_library(natgrad_report
  report_section.cc
  landscape_section.cc
  cart_pole_section.cc
  arm_section.cc
  estimator_quality_section.cc
  nac_diagnostics_section.cc
  footnote_two_section.cc
  paper_section.cc
  html_page.cc
  gnuplot.cc
  child_process.cc
  report_directory.cc
  report.cc)
add_library(natgrad::report ALIAS natgrad_report)
set_target_properties(natgrad_report PROPERTIES EXPORT_NAME report)
target_compile_features(natgrad_report PUBLIC cxx_std_20)
target_include_directories(natgrad_report PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(natgrad_report PUBLIC natgrad::arm natgrad::core
                      PRIVATE OpenMP::OpenMP_CXX pugixml::pugixml natgrad_warnings)
