// A hand mesh model with MANO's structure (Romero et al. 2017, "Embodied Hands"): a
// template mesh, a joint regressor, linear blend skinning weights over MANO's 16-joint
// tree (mano_layout.h), shape blend shapes, pose blend shapes over the 135 entries of
// R_j - I, and the 45-dimensional PCA pose space with its mean. The arrays are MANO's
// own (hoikit hand-model import of a user's MANO_RIGHT.pkl / MANO_LEFT.pkl) or those
// of hoikit's licence-free stand-in (standin_hand.h), which is NOT MANO.
//
// The model frame is the frame of the file's template: for MANO, MANO's rest frame
// (metres); for the stand-in, hoikit's hand frame with its origin at the wrist joint
// (hand_model.h: +y distal, +x towards the thumb of a right hand, +z palmar). The
// forward pass (linear blend skinning) is in mesh_skinning.h; the file format in
// io/hands/hand_mesh_file.h; docs/hand_model.md describes both.
//
// The arrays are kept in the memory order of MANO's numpy arrays (C order), so a file
// reads straight into them: shapedirs (V, 3, S) is the row-major 3V x S matrix
// shape_dirs with row 3v + k for coordinate k (x, y, z) of vertex v.
//
// posedirs are float32, as smplx and manotorch hold them (float32 tensors): MANO's
// pickle has float64, rounded once on import (hoikit hand-model import), a relative
// change of at most 2^-24 = 6e-8 per value. A vertex's pose offset sum_p posedirs_vp f_p
// then moves by at most 2^-24 sum_p |posedirs_vp| |f_p| <= 2^-23 sum_p |posedirs_vp|
// (|f_p| <= 2: entries of R - I); the importer prints that bound for the file
// (docs/hand_model.md: 0.25 um for a random pickle with 1 cm blend shapes, whose pose
// with features within +-0.3 moves by at most 1.9 nm). The forward pass multiplies
// them in double precision (each float converts to a double exactly), so it agrees
// with MANO's formulas on the model's arrays to ~1e-16 m (tools/mano/lbs_reference.py
// reads the same float32 values). Half the bytes is what makes the 778-vertex forward
// pass fast: 1.26 MB instead of 2.5 MB streamed per pass (mesh_blocks.h). posedirs may
// also hold values rounded to half precision (pose_dirs_half.h: the stand-in's, and an
// import's with --posedirs half or auto when its bound is small); they are still
// float32 values, which the whole-mesh pass then reads as 16-bit halves.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/hand/mano_layout.h"
#include "hoikit/hand/mesh_blocks.h"
#include "hoikit/hand/skeleton.h"

namespace hoikit {

using RowMatrixXd =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixXf =
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Where a model's arrays come from. MANO-derived arrays stay under MANO's licence
// (mano.is.tue.mpg.de): hoikit never ships them, and says so when it prints a model.
enum class HandMeshOrigin { kStandIn, kMano };

struct HandMeshArrays {
  std::string description;  // free text: the source file, the tool that made it
  HandSide side = HandSide::kRight;
  HandMeshOrigin origin = HandMeshOrigin::kStandIn;
  // MANO_LEFT's x components of shapedirs were negated on import (vchoutas/smplx#48, see
  // docs/hand_model.md "Left hands").
  bool left_shapedirs_fixed = false;

  Eigen::Matrix3Xd template_vertices;  // v_template (V, 3): column v, metres
  Eigen::Matrix3Xi faces;              // f (F, 3): column f, vertex ids
  RowMatrixXd joint_regressor;         // J_regressor (16, V); rows are joint weights
  // weights (V, 16) in C order = this 16 x V column-major matrix: column v holds the
  // skinning weights of vertex v over the 16 joints.
  Eigen::Matrix<double, kMeshJoints, Eigen::Dynamic> skinning_weights;
  std::array<int, kMeshJoints> parents = kManoParents;  // kintree_table[0]
  RowMatrixXd shape_dirs;      // shapedirs (V, 3, S): 3V x S, metres per unit beta
  RowMatrixXf pose_dirs;       // posedirs (V, 3, 135): 3V x 135, float32 (above),
                               // metres per unit of the pose feature (R_j - I)[a][b]
                               // at column 9 (j - 1) + 3 a + b
  RowMatrixXd pca_components;  // hands_components (C, 45): row c is component c
  Eigen::VectorXd pca_mean;    // hands_mean (45), radians (15 axis-angles)
  std::array<int, kMeshTips> tip_vertices{};  // thumb, index, middle, ring, pinky

  int num_vertices() const { return static_cast<int>(template_vertices.cols()); }
  int num_faces() const { return static_cast<int>(faces.cols()); }
  int num_shape() const { return static_cast<int>(shape_dirs.cols()); }
  int num_pca_components() const { return static_cast<int>(pca_components.rows()); }
};

// A problem with a model's arrays: `field` is the array's file name ("posedirs").
struct HandMeshArraysIssue {
  std::string field;
  std::string what;
};

// The first problem found in `arrays`, or nullopt: sizes that do not agree with
// v_template's V or with MANO's structure (16 joints, 135 pose features, 45 pose
// dimensions, 1..45 PCA components, 1..300 shape directions), face or tip vertex ids
// outside [0, V), a kinematic tree other than MANO's, a value that is not finite.
std::optional<HandMeshArraysIssue> FindHandMeshArraysIssue(const HandMeshArrays& arrays);

// A model ready for the forward pass: the arrays, checked, and the joints' linear
// dependence on the shape precomputed.
class HandMeshModel {
 public:
  // Throws hoikit::Error (kBadInput, field = the array) when FindHandMeshArraysIssue
  // finds a problem.
  explicit HandMeshModel(HandMeshArrays arrays);

  const HandMeshArrays& arrays() const { return arrays_; }
  int num_vertices() const { return arrays_.num_vertices(); }
  int num_shape() const { return arrays_.num_shape(); }

  // J_regressor v_template (metres) and J_regressor shapedirs (48 x S, row 3 j + k,
  // metres per unit beta). MANO regresses the joints from the shaped template,
  // J(beta) = J_regressor (v_template + shapedirs beta); being linear, that equals
  // joint_template + joint_shape_dirs beta, which costs 48 S operations instead of
  // 3 V (16 + S).
  const Eigen::Matrix<double, 3, kMeshJoints>& joint_template() const {
    return joint_template_;
  }
  const RowMatrixXd& joint_shape_dirs() const { return joint_shape_dirs_; }

  // The nonzero skinning weights of each vertex: entries weight_begin(v) ..
  // weight_begin(v + 1) - 1 of weight_joints() / weight_values(). Skipping zero weights
  // changes no result (a zero weight adds exactly zero).
  int weight_begin(int vertex) const { return weight_begin_[vertex]; }
  const std::vector<int>& weight_begins() const { return weight_begin_; }  // V + 1
  const std::vector<int>& weight_joints() const { return weight_joints_; }
  const std::vector<double>& weight_values() const { return weight_values_; }
  // Nonzero weights per vertex, on average (16 = dense).
  double mean_weights_per_vertex() const {
    return static_cast<double>(weight_values_.size()) / num_vertices();
  }
  // The blend shapes regrouped for the whole-mesh pass (mesh_blocks.h).
  const HandMeshBlocks& blocks() const { return blocks_; }

 private:
  HandMeshArrays arrays_;
  Eigen::Matrix<double, 3, kMeshJoints> joint_template_;
  RowMatrixXd joint_shape_dirs_;
  std::vector<int> weight_begin_;
  std::vector<int> weight_joints_;
  std::vector<double> weight_values_;
  HandMeshBlocks blocks_;
};

}  // namespace hoikit
