# Synthetic worlds in memory, with their ground truth, and the renderer. Writing a
# world to a session folder is a pipeline stage (pipeline/simulate_*_stage.h).
hoikit_library(sim LAYER 6
  SOURCES scene.cc aruco_pattern.cc wide_camera.cc camera_rays.cc render.cc
          mass_model.cc grasp_forces.cc box_panels.cc gripper.cc box_world.cc
          visible_corners.cc calib_views.cc board_texture.cc board_rig_world.cc
          hands_mono.cc hands_mono_detector.cc
          hand_motion.cc hands_multiview_world.cc held_object.cc
          handover_scene.cc handover_render.cc handover_detector.cc handover_world.cc
          surface_markers_world.cc
  DEPS io_base markers ranging multiview interaction object_pose physics
  EXTERNAL opencv_core opencv_imgproc opencv_imgcodecs opencv_aruco)

hoikit_test(sim
  SOURCES wide_camera_test.cc render_test.cc grasp_forces_test.cc calib_views_test.cc
          board_rig_world_test.cc hands_mono_test.cc hands_multiview_world_test.cc
  DEPS sim)
target_link_libraries(hoikit_sim_test PRIVATE opencv_aruco opencv_calib3d)

# The handover world: its script visits every state, distractors stay out of reach.
hoikit_test(sim_handover
  SOURCES handover_world_test.cc
  DEPS sim)
