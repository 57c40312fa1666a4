natgrad_library(io ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES json_writer.cc json_reader.cc system_file.cc mdp_file.cc interrupt_cleanup.cc
  EXCEPT natgrad/io/json_reader.h  # the readers' simdjson helpers
  PUBLIC natgrad::model
  PRIVATE simdjson::simdjson nlohmann_json::nlohmann_json)
