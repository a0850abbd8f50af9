#include "hoikit/hand/standin_hand.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "hoikit/hand/finger_keypoints.h"
#include "hoikit/hand/hand_model.h"
#include "hoikit/hand/mano_layout.h"
#include "hoikit/hand/pose_dirs_half.h"

namespace hoikit {
namespace {

// Moves finger f's four keypoints (base .. tip) by `offset`.
void TranslateFinger(StandInGeometry* g, int f, const Eigen::Vector3d& offset) {
  for (int i = 0; i < 4; ++i) g->joints[kFingerBaseKeypoint[f] + i] += offset;
}

// Scales finger f's keypoints beyond its base about the base.
void ScaleFinger(StandInGeometry* g, int f, double s) {
  const Eigen::Vector3d base = g->joints[kFingerBaseKeypoint[f]];
  for (int i = 1; i < 4; ++i) {
    Eigen::Vector3d& p = g->joints[kFingerBaseKeypoint[f] + i];
    p = base + s * (p - base);
  }
}

// The flexion axis of finger f (positive = towards the palm), as hand_model.cc bends
// it: for the fingers distal x palmar normal, for the thumb about an axis tilted from
// the palm normal.
Eigen::Vector3d FlexionAxis(const StandInFrames& frames, int f) {
  const Eigen::Vector3d palmar =
      f == 0 ? Eigen::Vector3d(-0.5, 0.0, 1.0).normalized() : Eigen::Vector3d::UnitZ();
  return frames.distal[f].cross(palmar).normalized();
}

// A 45-vector (joints 1..15, axis-angles) with `angle` * axis at MANO joint `joint`.
void AddRotation(Eigen::VectorXd* pose, int joint, const Eigen::Vector3d& axis,
                 double angle) {
  pose->segment<3>(3 * (joint - 1)) += angle * axis;
}

// The six synergies, then the standard basis, orthonormalised (Gram-Schmidt).
RowMatrixXd PcaBasis(const StandInFrames& frames) {
  const Eigen::Vector3d towards_thumb = -Eigen::Vector3d::UnitZ();
  std::vector<Eigen::VectorXd> rows;
  auto synergy = [&]() -> Eigen::VectorXd& {
    rows.push_back(Eigen::VectorXd::Zero(kMeshHandPoseDims));
    return rows.back();
  };
  Eigen::VectorXd& close = synergy();
  for (int f = 1; f <= 4; ++f) {
    const Eigen::Vector3d a = FlexionAxis(frames, f);
    AddRotation(&close, kManoJointsOfFinger[f][0], a, 1.0);
    AddRotation(&close, kManoJointsOfFinger[f][1], a, 1.1);
    AddRotation(&close, kManoJointsOfFinger[f][2], a, 0.7);
  }
  AddRotation(&close, 13, FlexionAxis(frames, 0), 0.3);
  AddRotation(&close, 14, FlexionAxis(frames, 0), 0.5);
  AddRotation(&close, 15, FlexionAxis(frames, 0), 0.6);
  Eigen::VectorXd& spread = synergy();
  const double spread_amount[5] = {0.0, 1.0, 0.0, -0.6, -1.2};
  for (int f = 1; f <= 4; ++f) {
    AddRotation(&spread, kManoJointsOfFinger[f][0], towards_thumb, spread_amount[f]);
  }
  Eigen::VectorXd& oppose = synergy();
  AddRotation(&oppose, 13, FlexionAxis(frames, 0), 0.8);
  AddRotation(&oppose, 13, frames.distal[0], 0.6);
  AddRotation(&oppose, 14, FlexionAxis(frames, 0), 0.4);
  Eigen::VectorXd& point = synergy();
  for (int f = 1; f <= 4; ++f) {
    for (int j = 0; j < 3; ++j) {
      AddRotation(&point, kManoJointsOfFinger[f][j], FlexionAxis(frames, f), f == 1 ? -1.0 : 1.0);
    }
  }
  Eigen::VectorXd& pinch = synergy();
  for (int j = 0; j < 3; ++j) {
    AddRotation(&pinch, kManoJointsOfFinger[0][j], FlexionAxis(frames, 0), 0.6);
    AddRotation(&pinch, kManoJointsOfFinger[1][j], FlexionAxis(frames, 1), j == 1 ? 0.9 : 0.6);
  }
  Eigen::VectorXd& hook = synergy();
  for (int f = 1; f <= 4; ++f) {
    AddRotation(&hook, kManoJointsOfFinger[f][0], FlexionAxis(frames, f), -0.4);
    AddRotation(&hook, kManoJointsOfFinger[f][1], FlexionAxis(frames, f), 1.2);
    AddRotation(&hook, kManoJointsOfFinger[f][2], FlexionAxis(frames, f), 1.0);
  }
  for (int i = 0; i < kMeshHandPoseDims; ++i) {
    rows.push_back(Eigen::VectorXd::Unit(kMeshHandPoseDims, i));
  }
  RowMatrixXd basis(kMeshHandPoseDims, kMeshHandPoseDims);
  int count = 0;
  for (Eigen::VectorXd row : rows) {
    if (count == kMeshHandPoseDims) break;
    for (int k = 0; k < count; ++k)
      row -= basis.row(k).dot(row) * basis.row(k).transpose();
    if (row.norm() < 1e-6) continue;  // dependent on the rows before it
    basis.row(count++) = row.normalized();
  }
  return basis;
}

Eigen::VectorXd RelaxedMean(const StandInFrames& frames) {
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(kMeshHandPoseDims);
  for (int f = 1; f <= 4; ++f) {
    const double more = 0.05 * (f - 1);  // the ulnar fingers curl a little more
    AddRotation(&mean, kManoJointsOfFinger[f][0], FlexionAxis(frames, f), 0.25 + more);
    AddRotation(&mean, kManoJointsOfFinger[f][1], FlexionAxis(frames, f), 0.35 + more);
    AddRotation(&mean, kManoJointsOfFinger[f][2], FlexionAxis(frames, f), 0.2 + more);
  }
  AddRotation(&mean, 13, FlexionAxis(frames, 0), 0.15);
  AddRotation(&mean, 14, FlexionAxis(frames, 0), 0.2);
  AddRotation(&mean, 15, FlexionAxis(frames, 0), 0.2);
  return mean;
}

// The left hand: the right one mirrored through x = 0. A rotation R becomes M R M
// (M = diag(-1, 1, 1)), so an axis-angle w becomes (w_x, -w_y, -w_z), an entry
// (a, b) of R - I changes sign with m_a m_b, and a displacement's x changes sign.
void MirrorToLeft(HandMeshArrays* a) {
  constexpr double m[3] = {-1.0, 1.0, 1.0};
  a->side = HandSide::kLeft;
  a->template_vertices.row(0) *= -1.0;
  a->faces.row(1).swap(a->faces.row(2));
  for (int v = 0; v < a->num_vertices(); ++v) {
    a->shape_dirs.row(3 * v) *= -1.0;
    for (int k = 0; k < 3; ++k) {
      for (int p = 0; p < kMeshPoseFeatures; ++p) {
        const int entry = p % 9;
        a->pose_dirs(3 * v + k, p) *= m[k] * m[entry / 3] * m[entry % 3];
      }
    }
  }
  for (int i = 0; i < kMeshHandPoseDims; ++i) {
    if (i % 3 == 0) continue;
    a->pca_components.col(i) *= -1.0;
    a->pca_mean(i) *= -1.0;
  }
}

}  // namespace

StandInGeometry StandInRestGeometry() {
  const auto p =
      HandKeypointsInHand(AverageHandShape(), HandArticulation{}, HandSide::kRight);
  StandInGeometry g;
  for (int k = 0; k < kNumHandKeypoints; ++k) g.joints[k] = p[k] - p[kWrist];
  g.finger_radius = {0.0105, 0.0095, 0.0098, 0.0092, 0.0082};
  g.thickness = 0.88;
  g.wrist_half_width = 0.030;
  g.wrist_half_thickness = 0.019;
  g.knuckle_half_width = 0.0105;
  g.knuckle_half_thickness = 0.0135;
  return g;
}

StandInGeometry ShapedStandInGeometry(const StandInGeometry& base, int direction,
                                      double amount) {
  StandInGeometry g = base;
  const auto girth = [&](double s) {
    for (double& r : g.finger_radius) r *= s;
    g.wrist_half_thickness *= s;
    g.knuckle_half_thickness *= s;
  };
  switch (direction) {
    case 0: {  // size, about the wrist
      const double s = 1.0 + 0.06 * amount;
      for (auto& p : g.joints) p *= s;
      girth(s);
      g.wrist_half_width *= s;
      g.knuckle_half_width *= s;
      break;
    }
    case 1:  // palm width: the finger bases move sideways, the palm widens
      for (int f = 0; f < 5; ++f) {
        TranslateFinger(&g, f, {0.05 * amount * base.joints[kFingerBaseKeypoint[f]].x(), 0, 0});
      }
      g.wrist_half_width *= 1.0 + 0.05 * amount;
      g.knuckle_half_width *= 1.0 + 0.05 * amount;
      break;
    case 2:  // palm length: the finger bases move distally
      for (int f = 0; f < 5; ++f) {
        TranslateFinger(&g, f, {0, 0.05 * amount * base.joints[kFingerBaseKeypoint[f]].y(), 0});
      }
      break;
    case 3:
      for (int f = 1; f <= 4; ++f) ScaleFinger(&g, f, 1.0 + 0.05 * amount);
      break;
    case 4:
      ScaleFinger(&g, 0, 1.0 + 0.06 * amount);
      break;
    case 5:
      girth(1.0 + 0.08 * amount);
      break;
    default:  // 6..9: one finger's length
      ScaleFinger(&g, direction - 5, 1.0 + 0.04 * amount);
      break;
  }
  return g;
}

HandMeshArrays StandInHandArrays(HandSide side) {
  const StandInGeometry base = StandInRestGeometry();
  const StandInFrames frames = StandInFramesOf(base);
  StandInMesh mesh = BuildStandInMesh(base, frames);
  mesh.regressor[13] = EnclosingTetrahedron(mesh.vertices, base.joints[kThumbCmc]);
  const int num_vertices = static_cast<int>(mesh.vertices.size());
  HandMeshArrays a;
  a.description =
      "hoikit stand-in hand (procedural, licence-free; NOT MANO): MANO's structure, "
      "hoikit's average hand, wrist at the origin of hoikit's hand frame";
  a.origin = HandMeshOrigin::kStandIn;
  a.template_vertices.resize(3, num_vertices);
  for (int v = 0; v < num_vertices; ++v) a.template_vertices.col(v) = mesh.vertices[v];
  a.faces.resize(3, static_cast<Eigen::Index>(mesh.faces.size()));
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) a.faces.col(f) = mesh.faces[f];
  a.joint_regressor = RowMatrixXd::Zero(kMeshJoints, num_vertices);
  for (int j = 0; j < kMeshJoints; ++j) {
    for (const auto& [v, w] : mesh.regressor[j]) a.joint_regressor(j, v) += w;
  }
  a.skinning_weights.setZero(kMeshJoints, num_vertices);
  RowMatrixXd pose_dirs = RowMatrixXd::Zero(3 * num_vertices, kMeshPoseFeatures);
  for (int v = 0; v < num_vertices; ++v) {
    const StandInVertexRole& role = mesh.roles[v];
    for (int i = 0; i < 3; ++i) {
      if (role.joints[i] >= 0) a.skinning_weights(role.joints[i], v) += role.weights[i];
    }
    if (role.bulge_joint > 0) {
      const Eigen::Vector3d centre = base.joints[KeypointOfManoJoint(role.bulge_joint)];
      const Eigen::Vector3d outwards = (mesh.vertices[v] - centre).normalized();
      for (int k = 0; k < 3; ++k) {
        for (int d = 0; d < 3; ++d) {  // the diagonal entries (d, d) of R_j - I
          pose_dirs(3 * v + k, 9 * (role.bulge_joint - 1) + 4 * d) =
              -kStandInBulge * outwards(k);
        }
      }
    }
  }
  // In half precision, as MANO's import does by default (pose_dirs_half.h).
  a.pose_dirs = RoundPoseDirsToHalf(pose_dirs);
  const int num_shape = static_cast<int>(kStandInShapeNames.size());
  a.shape_dirs.resize(3 * num_vertices, num_shape);
  for (int s = 0; s < num_shape; ++s) {
    const StandInMesh shaped =
        BuildStandInMesh(ShapedStandInGeometry(base, s, 1.0), frames);
    for (int v = 0; v < num_vertices; ++v) {
      a.shape_dirs.middleRows<3>(3 * v).col(s) = shaped.vertices[v] - mesh.vertices[v];
    }
  }
  a.pca_components = PcaBasis(frames);
  a.pca_mean = RelaxedMean(frames);
  a.tip_vertices = mesh.tip_vertices;
  if (side == HandSide::kLeft) MirrorToLeft(&a);
  return a;
}

}  // namespace hoikit
