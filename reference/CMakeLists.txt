# The closed-form ground truth: on the model and the math layer only (no rollout, no
# estimators), so that what judges an estimator shares no code path with it.
natgrad_library(reference ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/reference/riccati_equation.cc natgrad/reference/lq_quantities.cc
          natgrad/reference/discounted_lq_reference.cc
          natgrad/reference/finite_horizon_lq_reference.cc
          natgrad/reference/finite_mdp_reference.cc natgrad/reference/open_loop_lq_reference.cc
          natgrad/reference/episodic_mdp_reference.cc
          natgrad/reference/average_cost_mdp_reference.cc natgrad/reference/policy_chain.cc
          natgrad/reference/lq_step_moments.cc natgrad/reference/mdp_step_distributions.cc
          natgrad/reference/finite_horizon_lq_advantages.cc
  PUBLIC natgrad::model
  PRIVATE LAPACK::LAPACK)
