# Every file format hoikit reads or writes, grouped by the domain it serves (as COLMAP
# keeps scene/reconstruction_io next to the types it writes). One library: formats of
# one domain use those of another (the session layout names the calibration files),
# and libraries of one layer may not link each other. The base it writes with is
# io/base (layer 1).
# io/dataset/file_sha256: the dataset manifest's digests (libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
hoikit_library(io LAYER 6
  SOURCES calibration/camera_yaml.cc calibration/intrinsics_yaml.cc
          calibration/rig_yaml.cc calibration/marker_map_csv.cc calibration/corners_csv.cc
          calibration/board_visibility_csv.cc calibration/surveyed_points_csv.cc
          calibration/marker_residuals_csv.cc
          calibration/board_print.cc calibration/colmap_rig.cc calibration/kalibr_camchain.cc
          calibration/mccalib_yaml.cc calibration/opencv_stereo_yaml.cc calibration/anipose_toml.cc
          calibration/rig_formats.cc
          tracking/pose_check.cc tracking/pose_yaml.cc tracking/contacts_csv.cc
          tracking/meshlab_project.cc tracking/step_finger_key.cc
          tracking/track_summary_json.cc
          physics/forces_csv.cc physics/mass_properties_yaml.cc
          physics/mass_properties_truth_yaml.cc physics/contact_forces_csv.cc
          physics/modular_object_yaml.cc
          dataset/file_sha256.cc dataset/dataset_index.cc dataset/dataset_manifest.cc
          hands/keypoints_jsonl.cc hands/keypoint_import.cc hands/sync_files.cc
          hands/hands3d_jsonl.cc hands/multiview_truth.cc hands/detection_drawing.cc
          hands/hand_mesh_file.cc hands/mesh_truth_jsonl.cc hands/hand_fit_jsonl.cc
          hands/hand_json.cc
          ranging/ranging_calibration_json.cc ranging/hands_mono_files.cc
          ranging/fit_files.cc
          benchmarks/eval_hand_files.cc benchmarks/bop_files.cc benchmarks/bop_dataset.cc
          benchmarks/ply_reader.cc benchmarks/fields_file.cc benchmarks/mesh_poses_csv.cc
          benchmarks/action_scores_csv.cc benchmarks/motion_csv.cc
          session/session.cc session/session_yaml.cc session/board_rig_folder.cc
          acquisition/capture_manifest.cc acquisition/forces_raw_csv.cc
          handover/json_fields.cc handover/depth_png.cc handover/object_classes_csv.cc
          handover/detections_jsonl.cc handover/robot_jsonl.cc handover/truth_jsonl.cc
          handover/handover_session.cc handover/results_jsonl.cc
          handover/keypoint_network_spec_json.cc handover/network_spec_fields.cc
          handover/hand_network_spec_json.cc
          batch/batch_manifest.cc batch/session_files.cc batch/batch_table.cc
  DEPS io_base markers hand handfit ranging metrics multiview sync tracking interaction object_pose physics
       detect
       calib
  EXTERNAL opencv_core nlohmann_json::nlohmann_json OpenSSL::Crypto z opencv_imgcodecs)
# hands/keypoints_jsonl parses with simdjson; private, as in io/base/CMakeLists.txt.
find_package(simdjson REQUIRED)
target_link_libraries(hoikit_io PRIVATE simdjson::simdjson)

hoikit_test(io
  SOURCES calibration/intrinsics_yaml_test.cc calibration/rig_yaml_test.cc
          calibration/marker_map_csv_test.cc calibration/corners_csv_test.cc
          calibration/marker_residuals_csv_test.cc
          calibration/rig_formats_test.cc calibration/board_print_test.cc
          tracking/pose_yaml_test.cc tracking/track_files_test.cc
          tracking/track_summary_json_test.cc
          physics/forces_csv_test.cc physics/mass_properties_yaml_test.cc
          physics/contact_forces_csv_test.cc physics/modular_object_yaml_test.cc
          dataset/dataset_files_test.cc
          hands/keypoints_jsonl_test.cc hands/keypoint_import_test.cc
          hands/sync_files_test.cc hands/hand_mesh_file_test.cc hands/hand_mesh_numpy_test.cc
          hands/hand_fit_jsonl_test.cc hands/hands3d_jsonl_test.cc
          benchmarks/eval_files_test.cc json_types_test.cc non_finite_writers_test.cc
          session/session_test.cc session/board_rig_folder_test.cc
          acquisition/acquisition_files_test.cc
          handover/handover_io_test.cc handover/hand_network_spec_json_test.cc
          batch/batch_files_test.cc
  DEPS io testing)
