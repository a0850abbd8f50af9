# What the commands print: the text tables and JSON of every stage's summary, one file
# per domain. Stages return summaries and never print; the CLI prints through these.
hoikit_library(report LAYER 8
  SOURCES report_values.cc calibrate_report.cc locate_report.cc compare_report.cc board_report.cc rig_report.cc
          track_report.cc run_report.cc demo_report.cc simulate_report.cc
          sync_report.cc hands_report.cc range_report.cc eval_report.cc
          hand_model_report.cc acquire_report.cc device_sim_report.cc handover_report.cc
          hand_fit_report.cc
          mass_report.cc physics_report.cc dataset_report.cc
          locate_points_report.cc interaction_report.cc batch_report.cc
          object_register_report.cc eval_actions_report.cc eval_motion_report.cc
  DEPS pipeline device batch
  EXTERNAL nlohmann_json::nlohmann_json)

hoikit_test(report
  SOURCES report_test.cc acquire_report_test.cc
  DEPS report)

# A stereo calibration's rig file read back against its table and JSON.
hoikit_test(report_calibrate
  SOURCES calibrate_report_test.cc
  DEPS report testing)
