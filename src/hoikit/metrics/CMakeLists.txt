hoikit_library(metrics LAYER 5
  SOURCES nearest_neighbor.cc hand_alignment.cc point_errors.cc fscore.cc
          accel_error.cc hand_eval.cc pose_error.cc ycb_auc.cc object_eval.cc
          mesh_inside.cc interaction.cc interaction_fields.cc motion_error.cc
          action_accuracy.cc grasp_synthesis.cc contact_area.cc
  DEPS geometry
  EXTERNAL Eigen3::Eigen nanoflann::nanoflann)

hoikit_test(metrics
  SOURCES nearest_neighbor_test.cc hand_alignment_test.cc point_errors_test.cc
          fscore_test.cc accel_error_test.cc hand_eval_test.cc pose_error_test.cc
          ycb_auc_test.cc object_eval_test.cc mesh_inside_test.cc interaction_test.cc
          interaction_fields_test.cc motion_error_test.cc grasp_synthesis_test.cc
  DEPS metrics testing)
