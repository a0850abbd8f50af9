# What the commands print: the text tables and JSON of every stage's summary, one file
# per domain. Stages return summaries and never print; the CLI prints through these.
hoikit_library(report LAYER 8
  SOURCES report_values.cc calibrate_report.cc locate_report.cc compare_report.cc board_report.cc rig_report.cc
          track_report.cc run_report.cc demo_report.cc simulate_report.cc
          sync_report.cc hands_report.cc range_report.cc touch_report.cc handover_live_report.cc eval_report.cc
          hand_model_report.cc acquire_report.cc device_sim_report.cc handover_report.cc
          hand_fit_report.cc
          mass_report.cc physics_report.cc dataset_report.cc
          locate_points_report.cc interaction_report.cc batch_report.cc
          object_register_report.cc eval_actions_report.cc eval_motion_report.cc
          eval_grasp_report.cc
          html_text.cc html_svg.cc html_svg_heatmap.cc html_session_data.cc
          html_corner_errors.cc
          html_track_summary.cc html_overview.cc html_calibration.cc
          html_camera_poses.cc html_tracking.cc html_physics.cc html_scene.cc
          html_report.cc html_hands_data.cc html_hands.cc html_ranging.cc
          html_scene_hands.cc ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cc
  DEPS pipeline device batch
  EXTERNAL nlohmann_json::nlohmann_json)

# The HTML report's stylesheet and scripts (web/report/), compiled in as strings.
set(html_assets ${PROJECT_SOURCE_DIR}/web/report/report.css
    ${PROJECT_SOURCE_DIR}/web/report/report.js ${PROJECT_SOURCE_DIR}/web/report/scene.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/html_assets.cc -DNAMESPACE=hoikit
          "-DINPUTS=ReportCss=${PROJECT_SOURCE_DIR}/web/report/report.css|ReportJs=${PROJECT_SOURCE_DIR}/web/report/report.js|ReportSceneJs=${PROJECT_SOURCE_DIR}/web/report/scene.js"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${html_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the HTML report's web assets" VERBATIM)
# Generated, and rebuilt whenever a web asset changes: compiled alone in a unity build.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/html_assets.cc
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

hoikit_test(report
  SOURCES report_test.cc acquire_report_test.cc
  DEPS report)

# A stereo calibration's rig file read back against its table and JSON.
hoikit_test(report_calibrate
  SOURCES calibrate_report_test.cc
  DEPS report testing)

# The HTML report: section builders against the summaries, absent and unreadable parts.
hoikit_test(report_html
  SOURCES html_report_test.cc
  DEPS report testing)

# The multi-view hands and ranging sections against independently computed summaries.
hoikit_test(report_html_hands
  SOURCES html_hands_test.cc
  DEPS report testing)
