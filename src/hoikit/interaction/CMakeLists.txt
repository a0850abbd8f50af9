# Hand–object interaction for handover (seed 002 §3): aligned depth, the proximity
# gate (box overlap persisting, depth proximity, geometric cues, hysteresis), object
# tracks, and the handover state machine with its events.
hoikit_library(interaction LAYER 5
  SOURCES pixel_box.cc pixel_mask.cc hand_mask.cc box_depth.cc object_tracks.cc gate_cues.cc proximity_gate.cc
          handover_state.cc motion_window.cc handover_tracker.cc scene_positions.cc
  DEPS hand
  EXTERNAL Eigen3::Eigen)

hoikit_test(interaction
  SOURCES pixel_box_test.cc box_depth_test.cc object_tracks_test.cc
          proximity_gate_test.cc handover_state_test.cc handover_tracker_test.cc
  DEPS interaction testing)
