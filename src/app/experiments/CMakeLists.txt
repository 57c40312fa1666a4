# The paper's experiments (section 4.1 on the cart-pole, 4.2 on movement primitives and the
# arm): an application of the library, used by the natgrad program and its report.
natgrad_app_library(experiments
  SOURCES cart_pole_experiment.cc reaching_experiment.cc arm_reaching.cc angle_sweep.cc
          estimator_quality.cc footnote_two.cc critic_information.cc
  PUBLIC natgrad::learners natgrad::arm
  PRIVATE OpenMP::OpenMP_CXX)
