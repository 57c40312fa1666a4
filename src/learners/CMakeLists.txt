# Learners step policies with estimates, or with the exact gradient (the paper's true vanilla
# and natural gradient baselines), so they link the references.
natgrad_library(learners ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/learners/trace.cc natgrad/learners/step_rule.cc natgrad/learners/angle_window.cc
          natgrad/learners/nac_learner.cc natgrad/learners/nac_diagnostics.cc
          natgrad/learners/critic_covariance.cc natgrad/learners/policy_improvement.cc
          natgrad/learners/true_gradient_learner.cc natgrad/learners/episodic_learner.cc
          natgrad/learners/summary_bytes.cc
  PUBLIC natgrad::estimators natgrad::reference
  PRIVATE OpenMP::OpenMP_CXX)
