natgrad_library(rollout ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/rollout/random_stream.cc natgrad/rollout/gaussian_vector.cc
          natgrad/rollout/episode.cc natgrad/rollout/transition_stream.cc
          natgrad/rollout/mdp_sampler.cc
  PUBLIC natgrad::model Boost::headers)
