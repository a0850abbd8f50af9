hoikit_library(geometry LAYER 1
  SOURCES rigid3.cc
  DEPS core
  EXTERNAL Eigen3::Eigen)

hoikit_test(geometry
  SOURCES rigid3_test.cc
  DEPS geometry)
