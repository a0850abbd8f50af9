# Readers of the benchmarks' evaluation files (pred.json, DexYCB text, BOP CSV /
# scene_gt.json / models_info.json, PLY, fields JSON). Layer 5 beside io/, to be merged
# into it once io/ settles.
hoikit_library(evalio LAYER 5
  SOURCES hand_files.cc bop_files.cc ply_reader.cc fields_file.cc
  DEPS metrics core
  EXTERNAL nlohmann_json::nlohmann_json)

hoikit_test(evalio
  SOURCES evalio_test.cc
  DEPS evalio)
