# The estimators see episodes and policies, never the closed forms they are judged against:
# they do not link natgrad::reference.
natgrad_library(estimators ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES score_sums.cc likelihood_ratio.cc episodic_nac.cc quadratic_features.cc
          lstdq_critic.cc all_action.cc finite_difference.cc episodic_direction.cc
          gpomdp_stream.cc
  PUBLIC natgrad::rollout
  PRIVATE OpenMP::OpenMP_CXX)
