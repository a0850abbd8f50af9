# The small base every file format is written with: CSV, YAML/FileStorage helpers,
# JSON documents, PLY and PNG, line-numbered issues, whole-file reading.
# json_stream: large JSON files element by element with simdjson (libsimdjson-dev).
find_package(simdjson REQUIRED)
hoikit_library(io_base LAYER 1
  SOURCES csv.cc csv_keys.cc file_storage.cc image_file.cc json_documents.cc json_lines.cc
          json_value.cc
          json_stream.cc ply_writer.cc png_file.cc
          yaml_key_line.cc
          whole_file.cc jpeg_decoder.cc png_decoder.cc
  DEPS core
  EXTERNAL Eigen3::Eigen opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json
           JPEG::JPEG PNG::PNG)
# Private: simdjson's compile definition (SIMDJSON_THREADS_ENABLED) stays out of the
# libraries above io_base, which would otherwise all be rebuilt.
target_link_libraries(hoikit_io_base PRIVATE simdjson::simdjson)

hoikit_test(io_base
  SOURCES csv_test.cc whole_file_test.cc image_file_test.cc json_lines_test.cc json_value_test.cc
          json_stream_test.cc
          yaml_key_line_test.cc
  DEPS io_base testing)
