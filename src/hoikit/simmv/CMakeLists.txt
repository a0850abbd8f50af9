# Layer 5 (synthetic worlds): the multi-view hand capture of issue 7. It writes its
# session through handio and io (layer 5), so its number sits above theirs.
hoikit_library(simmv LAYER 5.4
  SOURCES rigs.cc hand_motion.cc hands_multiview_world.cc session_files.cc
  DEPS handio hand
  EXTERNAL nlohmann_json::nlohmann_json)

hoikit_test(simmv
  SOURCES hands_multiview_world_test.cc end_to_end_test.cc
  DEPS simmv)
