natgrad_library(io ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/io/json_writer.cc natgrad/io/json_reader.cc natgrad/io/system_file.cc
          natgrad/io/mdp_file.cc natgrad/io/interrupt_cleanup.cc natgrad/io/standard_output.cc
  EXCEPT natgrad/io/json_reader.h  # the readers' simdjson helpers
  PUBLIC natgrad::model
  PRIVATE simdjson::simdjson nlohmann_json::nlohmann_json)
