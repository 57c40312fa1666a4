natgrad_library(rollout ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES random_stream.cc gaussian_vector.cc episode.cc transition_stream.cc mdp_sampler.cc
  PUBLIC natgrad::model Boost::headers)
