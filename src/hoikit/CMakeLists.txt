# Layers bottom to top (DESIGN.md). A folder may link only folders on a lower layer,
# added before it; hoikit_library() checks this.
add_subdirectory(core)      # 0
add_subdirectory(geometry)  # 1
add_subdirectory(camera)    # 2
add_subdirectory(hand)      # 3 (hoikit_hand: skeleton and synthetic hand)
# 3: markers, hand/skeleton   4: calib, tracking, hand, ranging, interaction, physics, metrics
add_subdirectory(markers)   # 3
add_subdirectory(calib)     # 4
add_subdirectory(ranging)   # 4
add_subdirectory(metrics)   # 4
add_subdirectory(multiview) # 4
add_subdirectory(sync)      # 4
add_subdirectory(tracking)  # 4.5 (after calib, whose marker PnP it uses)
# 5: io, sim, acquisition, detect   6: pipeline, report
add_subdirectory(io)        # 5
add_subdirectory(handio)    # 5 (after io, which it uses)
add_subdirectory(simmv)     # 5 (multi-view hands world; after handio)
add_subdirectory(sim)       # 5 (after io, which it uses)
add_subdirectory(detect)    # 5 (OpenCV DNN hand detector)
add_subdirectory(pipeline)  # 6
