# hoikit_bench(NAME SOURCES file... LIBS target...): a Google Benchmark (or plain timing)
# program under bench/, with the source tree on its include path.
function(hoikit_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
endfunction()

# The metrics benchmark: a plain program timing the hand and object metrics
# at the size of HO-3D v3's evaluation set; see the comment at the top of the file.
hoikit_bench(hoikit_metrics_bench SOURCES metrics_bench.cc
             LIBS hoikit_metrics)

# The triangulation benchmark: keypoints per second per core with 12 views.
hoikit_bench(hoikit_triangulate_bench SOURCES triangulate_bench.cc
             LIBS hoikit_multiview hoikit_testing benchmark::benchmark)

# The C++ side of python/bench/parity_bench.py: the Python calls' work on their data.
hoikit_bench(hoikit_python_parity_bench SOURCES python_parity_bench.cc
             LIBS hoikit_io hoikit_multiview hoikit_metrics)

# The monocular ranging benchmark: per-frame cost of model1-4 and hoikit.
hoikit_bench(hoikit_ranging_bench SOURCES ranging_bench.cc
             LIBS hoikit_sim benchmark::benchmark)

# The hand detector benchmark: full/lite, with and without tracking.
hoikit_bench(hoikit_detect_bench SOURCES detect_bench.cc
             LIBS hoikit_detect opencv_imgcodecs benchmark::benchmark)
target_compile_definitions(hoikit_detect_bench PRIVATE HOIKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The calibration benchmark: calibrate and locate on the default session.
hoikit_bench(hoikit_calib_bench SOURCES calib_bench.cc
             LIBS hoikit_pipeline benchmark::benchmark)

# hoikit_bench: camera projection/unprojection per point, camera-ray
# precomputation, rendering one synthetic image, PNG encoding.
hoikit_bench(hoikit_bench SOURCES camera_bench.cc render_bench.cc
             LIBS hoikit_sim benchmark::benchmark)

# The object-pose benchmark: seed 004's cv::LMSolver (Euler angles, finite
# differences) against hoikit's tracking solver, time per step and pose error.
hoikit_bench(hoikit_track_bench SOURCES track_bench.cc
             LIBS hoikit_tracking hoikit_testing ${OpenCV_LIBS})

# The track stage on a session on disk: timing and ground-truth comparison.
hoikit_bench(hoikit_track_session_bench SOURCES track_session_bench.cc
             LIBS hoikit_report)
# The track stage against the single-threaded decoding of its images, in one run.
hoikit_bench(hoikit_track_decode_ratio_bench SOURCES track_decode_ratio_bench.cc
             LIBS hoikit_pipeline)
# hoikit calibrate against OpenCV's stereo_calib recipe on OpenCV's stereo sample.
hoikit_bench(hoikit_calibrate_stereo_ratio_bench SOURCES calibrate_stereo_ratio_bench.cc
             LIBS hoikit_pipeline ${OpenCV_LIBS})

# Acquisition overhead per step (trigger, capture, forces, write) against the motion
# time, with the fake box on a pseudo-terminal.
hoikit_bench(hoikit_acquire_bench SOURCES acquire_bench.cc
             LIBS hoikit_pipeline hoikit_acquire_testing benchmark::benchmark)

# The smooth triangulation: hand frames per second per core, 100-3000 frames.
hoikit_bench(hoikit_smooth_triangulation_bench SOURCES smooth_triangulation_bench.cc
             LIBS hoikit_multiview hoikit_testing benchmark::benchmark)
# The hand mesh model's forward pass: skeleton, 21 keypoints, the 778-vertex mesh
# (MANO's sizes), and the keypoints with Ceres Jets.
hoikit_bench(hoikit_hand_mesh_bench SOURCES hand_mesh_bench.cc
             LIBS hoikit_hand benchmark::benchmark)

# The multi-view hand fit: sequential warm-started and joint over a sequence, 12 views.
hoikit_bench(hoikit_hand_fit_bench SOURCES hand_fit_bench.cc
             LIBS hoikit_handfit hoikit_testing benchmark::benchmark)

# hoikit mass and hoikit physics (consistency check, CoM from forces) on a session on
# disk: the default session's object and forces.
hoikit_bench(hoikit_physics_bench SOURCES physics_bench.cc
             LIBS hoikit_pipeline benchmark::benchmark)

# Object registration (seed 003 C.1): Ceres against Adam, error and convergence basin.
hoikit_bench(hoikit_registration_bench SOURCES registration_bench.cc
             LIBS hoikit_registration hoikit_sim hoikit_testing benchmark::benchmark)

# Interaction fields (seed 003 §A): KD-tree against brute force, vertices per second.
hoikit_bench(hoikit_fields_bench SOURCES fields_bench.cc
             LIBS hoikit_metrics benchmark::benchmark)

# Objectron's detector + box keypoints + keypoint pose per frame against the networks'
# bare inference, and the proximity gate's saving.
hoikit_bench(hoikit_object_bench SOURCES object_bench.cc
             LIBS hoikit_detect hoikit_object_pose opencv_imgcodecs)
target_compile_definitions(hoikit_object_bench PRIVATE HOIKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hoikit batch on this machine against plain runs one after another (docs/batch.md).
hoikit_bench(hoikit_batch_bench SOURCES batch_bench.cc
             LIBS hoikit_core benchmark::benchmark)
target_compile_definitions(hoikit_batch_bench PRIVATE HOIKIT_EXECUTABLE="$<TARGET_FILE:hoikit>")
add_dependencies(hoikit_batch_bench hoikit)

# Keypoint JSON lines: a 20,000-line file read whole, and one line parsed.
hoikit_bench(hoikit_keypoints_jsonl_bench SOURCES keypoints_jsonl_bench.cc
             LIBS hoikit_io benchmark::benchmark)
# The live touch benchmark: bare landmark inference vs the whole `hoikit touch` loop
# on a 640x480 video, full and lite, with the ratio and the latency percentiles.
hoikit_bench(hoikit_touch_bench SOURCES touch_bench.cc
             LIBS hoikit_report hoikit_acquire_testing opencv_imgcodecs opencv_videoio
                  benchmark::benchmark)
target_compile_definitions(hoikit_touch_bench PRIVATE HOIKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# hoikit calibrate on the synthetic 4-camera ChArUco and AprilGrid sets against
# MC-Calib's time on this machine: detection and optimisation apart, wall and CPU.
hoikit_bench(hoikit_board_calibrate_ratio_bench SOURCES board_calibrate_ratio_bench.cc
             LIBS hoikit_pipeline)
