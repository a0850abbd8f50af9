# Layer 5 (file formats): imports from other tools, the files of
# the synchronisation stage and the 3D keypoint output. It links io (also layer 5),
# so its number sits just above io's for the build's strict ordering.
hoikit_library(handio LAYER 5.2
  SOURCES json_documents.cc keypoint_import.cc sync_files.cc
          hand_batch.cc hands3d_jsonl.cc
  DEPS io hand multiview sync
  EXTERNAL nlohmann_json::nlohmann_json)

hoikit_test(handio
  SOURCES sync_files_test.cc keypoint_import_test.cc hand_batch_test.cc
  DEPS handio)
