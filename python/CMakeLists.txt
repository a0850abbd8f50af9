# The Python module: `import hoikit` on numpy arrays (docs/python.md). Built with
# Debian's pybind11 for Debian's Python 3 (/usr/bin/python3, which has numpy) into
# build/python/hoikit/ (the package: _hoikit.*.so, __init__.py, the .pyi stubs), so
# PYTHONPATH=build/python is all an import needs; `cmake --install` puts the package in
# <prefix>/lib/python3/dist-packages/hoikit. One binding file per bound area.
option(HOIKIT_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(NOT HOIKIT_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(HOIKIT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/hoikit)
# NO_EXTRAS: no link-time optimisation (minutes of serial LTO on a loaded machine).
pybind11_add_module(hoikit_python NO_EXTRAS
  module.cc arrays.cc options.cc errors.cc core.cc geometry.cc camera.cc calibration_io.cc
  triangulation.cc robust_triangulation.cc smoothing.cc markers.cc body_pose.cc
  sync.cc ranging.cc metrics.cc hand.cc object_metrics.cc fields.cc ranging_paper.cc
  hand_detections.cc sim_hands.cc sim_box.cc sim_hands_mono.cc
  sim_surface_markers.cc sim_board_rig.cc sim_handover.cc boards.cc intrinsics.cc hand_fit.cc)
# The rig, intrinsics and hand model files are compiled into the module from io/calibration/ rather
# than linked from hoikit_io: that library links every algorithm library (its formats
# store their types), which would all have to be compiled -fPIC (below) for four files.
target_sources(hoikit_python PRIVATE
  ${PROJECT_SOURCE_DIR}/src/hoikit/io/calibration/camera_yaml.cc
  ${PROJECT_SOURCE_DIR}/src/hoikit/io/calibration/intrinsics_yaml.cc
  ${PROJECT_SOURCE_DIR}/src/hoikit/io/calibration/rig_yaml.cc
  ${PROJECT_SOURCE_DIR}/src/hoikit/io/tracking/pose_check.cc
  ${PROJECT_SOURCE_DIR}/src/hoikit/io/hands/hand_mesh_file.cc)
# Likewise the pieces of sim/ (the hands-multiview and box worlds), detect/ (boards) and
# calib/ (intrinsics) that the bindings use: those libraries link many others (sim
# links object_pose, interaction, multiview, ...), about 90 files that would all have to
# be compiled -fPIC again, against the few compiled here. The handover world needs
# interaction/ and object_pose/ (18 files, no further hoikit dependencies), so those two
# are linked (and compiled -fPIC, below) rather than listed.
set(HOIKIT_SRC ${PROJECT_SOURCE_DIR}/src/hoikit)
target_sources(hoikit_python PRIVATE
  ${HOIKIT_SRC}/sim/hands_multiview_world.cc ${HOIKIT_SRC}/sim/hand_motion.cc
  ${HOIKIT_SRC}/sim/held_object.cc ${HOIKIT_SRC}/sim/box_world.cc
  ${HOIKIT_SRC}/sim/box_panels.cc ${HOIKIT_SRC}/sim/gripper.cc ${HOIKIT_SRC}/sim/aruco_pattern.cc
  ${HOIKIT_SRC}/sim/grasp_forces.cc ${HOIKIT_SRC}/sim/mass_model.cc ${HOIKIT_SRC}/sim/scene.cc
  ${HOIKIT_SRC}/sim/wide_camera.cc ${HOIKIT_SRC}/sim/visible_corners.cc
  ${HOIKIT_SRC}/sim/hands_mono.cc ${HOIKIT_SRC}/sim/hands_mono_detector.cc
  ${HOIKIT_SRC}/sim/surface_markers_world.cc ${HOIKIT_SRC}/sim/board_rig_world.cc
  ${HOIKIT_SRC}/sim/calib_views.cc ${HOIKIT_SRC}/sim/board_texture.cc
  ${HOIKIT_SRC}/sim/handover_world.cc ${HOIKIT_SRC}/sim/handover_scene.cc
  ${HOIKIT_SRC}/sim/handover_detector.cc ${HOIKIT_SRC}/sim/handover_render.cc
  ${HOIKIT_SRC}/detect/board_detection.cc ${HOIKIT_SRC}/detect/chessboard_detection.cc
  ${HOIKIT_SRC}/detect/chessboard_detector_choice.cc
  ${HOIKIT_SRC}/calib/intrinsics.cc ${HOIKIT_SRC}/calib/intrinsics_init.cc
  ${HOIKIT_SRC}/calib/coverage.cc ${HOIKIT_SRC}/calib/projection_uncertainty.cc)
target_link_libraries(hoikit_python PRIVATE hoikit_io_base hoikit_multiview hoikit_tracking
                      hoikit_sync hoikit_hand hoikit_ranging hoikit_metrics hoikit_handfit
                      hoikit_physics hoikit_interaction hoikit_object_pose Ceres::ceres
                      ${OpenCV_LIBS})
# The symbols of hoikit's static libraries stay inside the module, which exports only
# its init function.
target_link_options(hoikit_python PRIVATE -Wl,--exclude-libs,ALL)

# A shared object may contain only position-independent code, and Debian's compiler
# makes position-independent *executables'* code by default (-fPIE, which assumes that
# data lives in the program). So the hoikit libraries the module links, and the ones
# they link, are compiled -fPIC; the others (detect, sim, pipeline, ...) stay as they
# are. PIC costs nothing measurable on x86-64.
function(hoikit_python_position_independent target)
  get_target_property(links ${target} LINK_LIBRARIES)
  foreach(link ${links})
    if(link MATCHES "^hoikit_" AND TARGET ${link})
      get_target_property(done ${link} POSITION_INDEPENDENT_CODE)
      if(NOT done)
        set_target_properties(${link} PROPERTIES POSITION_INDEPENDENT_CODE ON)
        hoikit_python_position_independent(${link})
      endif()
    endif()
  endforeach()
endfunction()
hoikit_python_position_independent(hoikit_python)
set_target_properties(hoikit_python PROPERTIES OUTPUT_NAME _hoikit
                      LIBRARY_OUTPUT_DIRECTORY ${HOIKIT_PYTHON_DIR})

set(HOIKIT_PYTHON_FILES __init__.py errors.py __init__.pyi _hoikit.pyi _hoikit_measures.pyi
    _hoikit_worlds.pyi py.typed)
foreach(file ${HOIKIT_PYTHON_FILES})
  configure_file(hoikit/${file} ${HOIKIT_PYTHON_DIR}/${file} COPYONLY)
endforeach()

set(HOIKIT_PYTHON_INSTALL_DIR lib/python3/dist-packages/hoikit CACHE STRING
    "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS hoikit_python LIBRARY DESTINATION ${HOIKIT_PYTHON_INSTALL_DIR})
foreach(file ${HOIKIT_PYTHON_FILES})
  install(FILES ${HOIKIT_PYTHON_DIR}/${file} DESTINATION ${HOIKIT_PYTHON_INSTALL_DIR})
endforeach()

# The Python tests (unittest, no pytest needed): one CTest per file, each against
# ground truth or an independent numpy computation; docs/python.md's example runs too.
# No bytecode is written into the source tree (tests/helpers.py is imported).
set(HOIKIT_PYTHON_TEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
foreach(name camera cv2 calibration_io boards intrinsics triangulation smoothing markers sync
        ranging ranging_paper metrics objects_fields hand hand_files hand_fit sim stubs errors)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py -v)
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${HOIKIT_PYTHON_TEST_ENV}")
endforeach()
# The bindings against the CLI's own output, on files the test writes.
foreach(name cli sim_hands_mono sim_surface_markers sim_board_rig sim_handover)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py -v)
  set_tests_properties(python.${name} PROPERTIES
                       ENVIRONMENT "${HOIKIT_PYTHON_TEST_ENV};HOIKIT_CLI=$<TARGET_FILE:hoikit>")
endforeach()
add_test(NAME python.docs_example
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_doc_example.py
                 ${PROJECT_SOURCE_DIR}/docs/python.md)
set_tests_properties(python.docs_example PROPERTIES ENVIRONMENT "${HOIKIT_PYTHON_TEST_ENV}")
