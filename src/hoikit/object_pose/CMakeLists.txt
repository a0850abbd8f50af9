# An object's 6-DoF pose from predicted 2D keypoints (seed 002 §3.4): Objectron's 9
# box keypoints, EPnP starts, confidence-weighted robust Levenberg–Marquardt (Ceres),
# covariance, rejection of inconsistent keypoints, ambiguity.
hoikit_library(object_pose LAYER 5
  SOURCES box_keypoints.cc object_classes.cc keypoint_pose.cc epnp_start.cc keypoint_refinement.cc
          pose_covariance.cc pose_ambiguity.cc
  DEPS camera
  EXTERNAL Ceres::ceres opencv_calib3d opencv_core)

hoikit_test(object_pose
  SOURCES box_keypoints_test.cc keypoint_pose_test.cc
  DEPS object_pose metrics testing)

# Objectron's models on real photographs, lifted by the keypoint pose (skipped without
# the converted models).
hoikit_test(object_pose_photos
  SOURCES photo_pose_test.cc
  DEPS object_pose detect testing)
target_link_libraries(hoikit_object_pose_photos_test PRIVATE opencv_imgcodecs)
