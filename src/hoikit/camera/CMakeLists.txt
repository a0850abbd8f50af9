hoikit_library(camera LAYER 2
  SOURCES camera_models.cc camera.cc rig.cc camera_rigs.cc
  DEPS geometry
  EXTERNAL Ceres::ceres)

hoikit_test(camera
  SOURCES camera_test.cc camera_rigs_test.cc
  DEPS camera testing)
target_link_libraries(hoikit_camera_test PRIVATE ${OpenCV_LIBS})
