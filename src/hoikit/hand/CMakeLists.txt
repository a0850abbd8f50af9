hoikit_library(hand LAYER 3
  SOURCES skeleton.cc hand_model.cc
  DEPS camera
  EXTERNAL Eigen3::Eigen)

hoikit_test(hand
  SOURCES hand_model_test.cc
  DEPS hand)
