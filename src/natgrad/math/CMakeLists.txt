natgrad_library(math ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES matrix_checks.cc angles.cc quantiles.cc regularised_solve.cc sparse_solve.cc
          stein_equation.cc sparse_lu.cc fisher_solve.cc option_checks.cc
          sample_intervals.cc
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::headers SuiteSparse::CHOLMOD SuiteSparse::UMFPACK)
