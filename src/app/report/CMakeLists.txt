# The convergence report: an application of the library, used by the natgrad program.
natgrad_app_library(report
  SOURCES report_section.cc angle_table.cc landscape_section.cc cart_pole_section.cc arm_section.cc
          estimator_quality_section.cc nac_diagnostics_section.cc critic_information_section.cc
          footnote_two_section.cc
          ctest_junit.cc paper_section.cc html_page.cc gnuplot.cc child_process.cc report_directory.cc report.cc
  PUBLIC natgrad_app_experiments natgrad::core natgrad::verify
  PRIVATE OpenMP::OpenMP_CXX pugixml::pugixml)
