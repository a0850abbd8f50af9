# Layers bottom to top (docs/architecture.md). A library may link only libraries on a
# strictly lower layer, added before it; hoikit_library() checks this and refuses a
# layer that is not a whole number.
add_subdirectory(core)       # 0
add_subdirectory(geometry)   # 1
add_subdirectory(io/base)    # 1
add_subdirectory(camera)     # 2
add_subdirectory(physics)    # 2
add_subdirectory(testing)    # no layer: test helpers, linked only by tests
add_subdirectory(markers)    # 3
add_subdirectory(hand)       # 3
add_subdirectory(detect)     # 4
add_subdirectory(sync)       # 4
add_subdirectory(calib)      # 5
add_subdirectory(tracking)   # 5
add_subdirectory(multiview)  # 5
add_subdirectory(ranging)    # 5
add_subdirectory(metrics)    # 5
add_subdirectory(acquire)    # 5
add_subdirectory(object_pose)  # 5
add_subdirectory(interaction)  # 5
add_subdirectory(handfit)    # 5: hand mesh fitting (seed 003 C.3)
add_subdirectory(registration)  # 5: object mesh poses from surface markers
add_subdirectory(io)         # 6
add_subdirectory(sim)        # 6
add_subdirectory(device)     # 7: the simulated acquisition box (firmware core)
add_subdirectory(pipeline)   # 7
add_subdirectory(batch)      # 7: many sessions, locally or on Slurm
add_subdirectory(report)     # 8
