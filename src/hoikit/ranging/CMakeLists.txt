hoikit_library(ranging LAYER 5
  SOURCES observation.cc polynomial_fit.cc triangle_geometry.cc virtual_hand.cc
          triangle_ranging.cc palm_pose.cc palm_pnp_ranging.cc ranging_bound.cc one_euro.cc
          touch.cc evaluation.cc session_evaluation.cc detector_bias.cc online_bias.cc
          bound_comparison.cc information_bound.cc
  DEPS hand
  EXTERNAL Eigen3::Eigen)

hoikit_test(ranging
  SOURCES triangle_ranging_test.cc palm_pose_test.cc touch_test.cc detector_bias_test.cc
          ranging_degenerate_test.cc information_bound_test.cc
  DEPS ranging)
target_link_libraries(hoikit_ranging_test PRIVATE Ceres::ceres)
