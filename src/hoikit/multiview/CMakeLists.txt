hoikit_library(multiview LAYER 5
  SOURCES view_set.cc observation.cc refine_point.cc robust_point.cc
          batch_triangulation.cc evaluation.cc hand_batch.cc
  DEPS camera hand sync
  EXTERNAL Eigen3::Eigen Ceres::ceres)

hoikit_test(multiview
  SOURCES robust_point_test.cc batch_triangulation_test.cc hand_batch_test.cc
  DEPS multiview testing)
