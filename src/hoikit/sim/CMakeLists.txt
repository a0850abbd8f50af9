# Layer 5 of DESIGN.md ("sim: may use lower layers, io"). It links io, which is also
# on layer 5, so its number sits between 5 and 6 for the build's strict ordering.
hoikit_library(sim LAYER 5.5
  SOURCES random.cc png_file.cc scene.cc aruco_pattern.cc wide_camera.cc camera_rays.cc render.cc
          mass_model.cc grasp_forces.cc box_panels.cc gripper.cc box_world.cc
          visible_corners.cc calib_views.cc box_session.cc box_session_files.cc
          board_rig_world.cc board_rig_session.cc  # issue 3 (shared-board rig)
          hands_mono.cc hands_mono_detector.cc  # issue 5 (monocular hand ranging)
  DEPS io markers camera hand ranging
  EXTERNAL opencv_core opencv_imgproc opencv_imgcodecs opencv_aruco)

hoikit_test(sim
  SOURCES wide_camera_test.cc render_test.cc grasp_forces_test.cc calib_views_test.cc
  DEPS sim)
target_link_libraries(hoikit_sim_test PRIVATE opencv_aruco opencv_calib3d)

hoikit_test(sim_board_rig  # issue 3: the shared-board rig world
  SOURCES board_rig_world_test.cc
  DEPS sim)

hoikit_test(sim_hands_mono
  SOURCES hands_mono_test.cc
  DEPS sim)
