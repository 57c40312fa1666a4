# Learners step policies with estimates, or with the exact gradient (the paper's true vanilla
# and natural gradient baselines), so they link the references.
natgrad_library(learners ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES trace.cc step_rule.cc angle_window.cc nac_learner.cc nac_diagnostics.cc
          critic_covariance.cc policy_improvement.cc
          true_gradient_learner.cc episodic_learner.cc summary_bytes.cc
  PUBLIC natgrad::estimators natgrad::reference
  PRIVATE OpenMP::OpenMP_CXX)
