hoikit_library(io LAYER 5
  SOURCES csv.cc file_storage.cc camera_yaml.cc intrinsics_yaml.cc rig_yaml.cc
          pose_check.cc pose_yaml.cc marker_map_csv.cc corners_csv.cc
          reprojection_stats.cc session.cc session_yaml.cc forces_csv.cc step_finger_key.cc
          mass_properties_yaml.cc
          keypoints_jsonl.cc ranging_calibration_json.cc  # issue 5 (hand ranging)
          contacts_csv.cc ply_writer.cc meshlab_project.cc  # issue 4 (tracking)
          eval_hand_files.cc bop_files.cc ply_reader.cc fields_file.cc  # hoikit eval
  DEPS markers ranging metrics
  EXTERNAL opencv_core nlohmann_json::nlohmann_json)

hoikit_test(io
  SOURCES csv_test.cc intrinsics_yaml_test.cc rig_yaml_test.cc pose_yaml_test.cc
          marker_map_csv_test.cc corners_csv_test.cc session_test.cc
          reprojection_stats_test.cc forces_csv_test.cc mass_properties_yaml_test.cc
  DEPS io)

hoikit_test(io_keypoints
  SOURCES keypoints_jsonl_test.cc
  DEPS io)

hoikit_test(io_eval  # the benchmarks' evaluation files
  SOURCES eval_files_test.cc
  DEPS io)

hoikit_test(io_track  # issue 4: contacts CSV, PLY, MeshLab project
  SOURCES track_files_test.cc
  DEPS io)
