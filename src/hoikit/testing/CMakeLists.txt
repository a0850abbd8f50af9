# Helpers that only tests and benchmarks link: gmock matchers for Eigen types and
# Rigid3d, seeded random rotations and points, temporary folders, error messages, the
# test rigs and meshes. Outside the layers (hoikit_test_library): no hoikit_library may
# link it. Its compiled part needs only camera; the fixtures of higher layers
# (marker_box.h, point_batch.h, hand_models.h) are header-only, and the test that
# includes one links the library it names.
hoikit_test_library(testing
  SOURCES temp_dir.cc ring_rig.cc cameras.cc meshes.cc
  DEPS camera)

hoikit_test(testing
  SOURCES matchers_test.cc temp_dir_test.cc
  DEPS testing)
