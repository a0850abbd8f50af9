# Object mesh poses from markers on its surface (seed 003 C.1).
hoikit_library(registration LAYER 5
  SOURCES marker_loss.cc object_registration.cc object_registration_adam.cc
          global_registration.cc registration_bound.cc
  DEPS geometry
  EXTERNAL Eigen3::Eigen Ceres::ceres)

hoikit_test(registration
  SOURCES object_registration_test.cc global_registration_test.cc registration_bound_test.cc
  DEPS registration sim testing)
