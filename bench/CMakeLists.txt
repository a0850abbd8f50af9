
# The metrics benchmark: a plain program timing the hand and object metrics
# at the size of HO-3D v3's evaluation set; see the comment at the top of the file.
add_executable(hoikit_metrics_bench metrics_bench.cc)
target_link_libraries(hoikit_metrics_bench PRIVATE hoikit_metrics)

# The triangulation benchmark: keypoints per second per core with 12 views.
add_executable(hoikit_triangulate_bench triangulate_bench.cc)
target_link_libraries(hoikit_triangulate_bench PRIVATE hoikit_multiview hoikit_testing
                      benchmark::benchmark)
target_include_directories(hoikit_triangulate_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The monocular ranging benchmark: per-frame cost of model1-4 and hoikit.
add_executable(hoikit_ranging_bench ranging_bench.cc)
target_link_libraries(hoikit_ranging_bench PRIVATE hoikit_sim benchmark::benchmark)
target_include_directories(hoikit_ranging_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The hand detector benchmark: full/lite, with and without tracking.
add_executable(hoikit_detect_bench detect_bench.cc)
target_link_libraries(hoikit_detect_bench PRIVATE hoikit_detect opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(hoikit_detect_bench PRIVATE HOIKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The calibration benchmark: calibrate and locate on the default session.
add_executable(hoikit_calib_bench calib_bench.cc)
target_link_libraries(hoikit_calib_bench PRIVATE hoikit_pipeline benchmark::benchmark)
target_include_directories(hoikit_calib_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# hoikit_bench: camera projection/unprojection per point, camera-ray
# precomputation, rendering one synthetic image, PNG encoding.
add_executable(hoikit_bench camera_bench.cc render_bench.cc)
target_link_libraries(hoikit_bench PRIVATE hoikit_sim benchmark::benchmark)
target_include_directories(hoikit_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The object-pose benchmark: seed 004's cv::LMSolver (Euler angles, finite
# differences) against hoikit's tracking solver, time per step and pose error.
add_executable(hoikit_track_bench track_bench.cc)
target_link_libraries(hoikit_track_bench PRIVATE hoikit_tracking hoikit_testing ${OpenCV_LIBS})
target_include_directories(hoikit_track_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The track stage on a session on disk: timing and ground-truth comparison.
add_executable(hoikit_track_session_bench track_session_bench.cc)
target_link_libraries(hoikit_track_session_bench PRIVATE hoikit_report)
target_include_directories(hoikit_track_session_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Acquisition overhead per step (trigger, capture, forces, write) against the motion
# time, with the fake box on a pseudo-terminal.
add_executable(hoikit_acquire_bench acquire_bench.cc)
target_link_libraries(hoikit_acquire_bench PRIVATE hoikit_pipeline hoikit_acquire_testing
                      benchmark::benchmark)
target_include_directories(hoikit_acquire_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The smooth triangulation: hand frames per second per core, 100-3000 frames.
add_executable(hoikit_smooth_triangulation_bench smooth_triangulation_bench.cc)
target_link_libraries(hoikit_smooth_triangulation_bench PRIVATE hoikit_multiview
                      hoikit_testing benchmark::benchmark)
target_include_directories(hoikit_smooth_triangulation_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The hand mesh model's forward pass: skeleton, 21 keypoints, the 778-vertex mesh
# (MANO's sizes), and the keypoints with Ceres Jets.
add_executable(hoikit_hand_mesh_bench hand_mesh_bench.cc)
target_link_libraries(hoikit_hand_mesh_bench PRIVATE hoikit_hand benchmark::benchmark)
target_include_directories(hoikit_hand_mesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The multi-view hand fit: sequential warm-started and joint over a sequence, 12 views.
add_executable(hoikit_hand_fit_bench hand_fit_bench.cc)
target_link_libraries(hoikit_hand_fit_bench PRIVATE hoikit_handfit hoikit_testing
                      benchmark::benchmark)
target_include_directories(hoikit_hand_fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# hoikit mass and hoikit physics (consistency check, CoM from forces) on a session on
# disk: the default session's object and forces.
add_executable(hoikit_physics_bench physics_bench.cc)
target_link_libraries(hoikit_physics_bench PRIVATE hoikit_pipeline benchmark::benchmark)
target_include_directories(hoikit_physics_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Object registration (seed 003 C.1): Ceres against Adam, error and convergence basin.
add_executable(hoikit_registration_bench registration_bench.cc)
target_link_libraries(hoikit_registration_bench PRIVATE hoikit_registration hoikit_sim hoikit_testing
                      benchmark::benchmark)
target_include_directories(hoikit_registration_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Interaction fields (seed 003 §A): KD-tree against brute force, vertices per second.
add_executable(hoikit_fields_bench fields_bench.cc)
target_link_libraries(hoikit_fields_bench PRIVATE hoikit_metrics benchmark::benchmark)
target_include_directories(hoikit_fields_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
