hoikit_library(calib LAYER 5
  SOURCES coverage.cc intrinsics_init.cc intrinsics.cc camera_error.cc synthetic_views.cc
          board_rig_adjustment.cc
          extrinsics.cc board_rig.cc projection_uncertainty.cc
  DEPS markers
  EXTERNAL Ceres::ceres ${OpenCV_LIBS})

hoikit_test(calib
  SOURCES coverage_test.cc intrinsics_test.cc extrinsics_test.cc board_rig_test.cc
          projection_uncertainty_test.cc synthetic_views_test.cc intrinsics_degenerate_test.cc
  DEPS calib testing)
