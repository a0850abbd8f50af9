hoikit_library(ranging LAYER 4
  SOURCES observation.cc polynomial_fit.cc paper_geometry.cc virtual_hand.cc
          paper_models.cc palm_pose.cc hoikit_ranging.cc ranging_bound.cc one_euro.cc
          touch.cc evaluation.cc session_evaluation.cc detector_bias.cc
  DEPS hand geometry camera core
  EXTERNAL Eigen3::Eigen)

hoikit_test(ranging
  SOURCES paper_models_test.cc palm_pose_test.cc touch_test.cc detector_bias_test.cc
  DEPS ranging)
target_link_libraries(hoikit_ranging_test PRIVATE Ceres::ceres)
