natgrad_library(model ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES linear_quadratic_system.cc cart_pole.cc gaussian_linear_policy.cc finite_mdp.cc
          gridworld.cc three_state_chain.cc baxter_three_state.cc
  PUBLIC natgrad::math)
