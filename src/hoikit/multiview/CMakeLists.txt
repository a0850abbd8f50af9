hoikit_library(multiview LAYER 5
  SOURCES view_set.cc observation.cc refine_point.cc robust_point.cc
          batch_triangulation.cc evaluation.cc hand_batch.cc
          hand_tracks.cc smooth_triangulation.cc smooth_evaluation.cc
          anipose_formulation.cc
  DEPS camera hand sync
  EXTERNAL Eigen3::Eigen Ceres::ceres)

hoikit_test(multiview
  SOURCES robust_point_test.cc batch_triangulation_test.cc hand_batch_test.cc
          smooth_triangulation_test.cc robust_point_degenerate_test.cc
  DEPS multiview testing)
