hoikit_library(hand LAYER 3
  SOURCES skeleton.cc hand_model.cc
          keypoint_jacobian.cc mano_layout.cc mesh_block_sums.cc mesh_blocks.cc mesh_model.cc mesh_skinning.cc mesh_vertices.cc pose_dirs_half.cc standin_hand_mesh.cc standin_hand.cc
  DEPS camera
  EXTERNAL Eigen3::Eigen)

hoikit_test(hand
  SOURCES hand_model_test.cc
  DEPS hand)

# The MANO-structured hand mesh model: skinning against closed forms, Ceres Jets against
# doubles, the stand-in's mesh (closed, joints inside).
hoikit_test(hand_mesh
  SOURCES mesh_skinning_test.cc mesh_vertices_test.cc keypoint_jacobian_test.cc
          standin_hand_test.cc pose_dirs_half_test.cc
  DEPS hand metrics testing)
