# Tracking (issue 4): object and fingertip poses per step from multi-camera markers.
# Layer 4.5: an algorithm layer above calib, whose robust marker PnP it reuses.
hoikit_library(tracking LAYER 4.5
  SOURCES body_pose.cc body_views.cc track_sequence.cc rigid_grasp.cc contacts.cc
          error_direction.cc track_stats.cc reidentify.cc
  DEPS calib
  EXTERNAL Ceres::ceres)

hoikit_test(tracking
  SOURCES body_pose_test.cc track_sequence_test.cc track_stats_test.cc
  DEPS tracking)
