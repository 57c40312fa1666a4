natgrad_library(model ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/model/linear_quadratic_system.cc natgrad/model/cart_pole.cc
          natgrad/model/gaussian_linear_policy.cc natgrad/model/finite_mdp.cc
          natgrad/model/gridworld.cc natgrad/model/three_state_chain.cc
          natgrad/model/baxter_three_state.cc natgrad/model/parameterised_gaussian_policy.cc
          natgrad/model/gaussian_parameterisation.cc natgrad/model/mdp_policy.cc
          natgrad/model/tabular_mdp_policy.cc
  PUBLIC natgrad::math)
