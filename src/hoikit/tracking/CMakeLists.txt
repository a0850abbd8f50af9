# Object and fingertip poses per step from multi-camera marker detections.
hoikit_library(tracking LAYER 5
  SOURCES body_pose.cc body_pose_selection.cc body_pose_refinement.cc body_views.cc
          track_sequence.cc rigid_grasp.cc contacts.cc
          error_direction.cc track_stats.cc reidentify.cc
  DEPS markers
  EXTERNAL Ceres::ceres)

hoikit_test(tracking
  SOURCES body_pose_test.cc track_sequence_test.cc track_stats_test.cc body_pose_degenerate_test.cc
  DEPS tracking testing)
