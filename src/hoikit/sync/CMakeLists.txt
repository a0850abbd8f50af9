hoikit_library(sync LAYER 4
  SOURCES frame_times.cc synchronise.cc sync_matches.cc
  DEPS core)

hoikit_test(sync SOURCES synchronise_test.cc DEPS sync testing)
