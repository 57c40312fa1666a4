natgrad_library(math ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/math/matrix_checks.cc natgrad/math/angles.cc natgrad/math/quantiles.cc
          natgrad/math/regularised_solve.cc natgrad/math/sparse_solve.cc
          natgrad/math/stein_equation.cc natgrad/math/sparse_lu.cc natgrad/math/fisher_solve.cc
          natgrad/math/option_checks.cc natgrad/math/sample_intervals.cc
          natgrad/math/exact_number.cc natgrad/math/interruption.cc
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::headers SuiteSparse::CHOLMOD SuiteSparse::UMFPACK)
