# Multi-view hand mesh fitting (seed 003 C.3, Eq. 4-11): Ceres over a HandMeshModel's
# shape, pose and translation per frame, against 2D keypoints of every view and the
# triangulated 3D keypoints, with angle limits, temporal smoothness, a shape prior and,
# with an object mesh, penetration and attraction.
hoikit_library(handfit LAYER 5
  SOURCES angle_limits.cc contact.cc hand_fit.cc hand_fit_sequence.cc keypoint_cost.cc
  DEPS hand geometry core
  EXTERNAL Eigen3::Eigen Ceres::ceres)

hoikit_test(handfit
  SOURCES hand_fit_test.cc contact_test.cc keypoint_cost_test.cc
  DEPS handfit testing)
