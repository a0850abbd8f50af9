#include "hoikit/sim/held_object.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "hoikit/geometry/rotation.h"

namespace hoikit {

TriangleMesh SphereMesh(double radius, int rings, int segments) {
  TriangleMesh mesh;
  const int num_vertices = 2 + (rings - 1) * segments;
  mesh.vertices.resize(3, num_vertices);
  mesh.vertices.col(0) = Eigen::Vector3d(0.0, 0.0, radius);
  mesh.vertices.col(num_vertices - 1) = Eigen::Vector3d(0.0, 0.0, -radius);
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double azimuth = 2.0 * std::numbers::pi * s / segments;
      mesh.vertices.col(1 + (r - 1) * segments + s) =
          radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                   std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
  const auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<Eigen::Vector3i> faces;
  for (int s = 0; s < segments; ++s) {
    faces.emplace_back(0, at(1, s), at(1, s + 1));
    faces.emplace_back(num_vertices - 1, at(rings - 1, s + 1), at(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      faces.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  mesh.faces.resize(3, static_cast<Eigen::Index>(faces.size()));
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.col(f) = faces[f];
  return mesh;
}

namespace {

double NearestVertex(const Eigen::Matrix3Xd& vertices, const Eigen::Vector3d& p) {
  return (vertices.colwise() - p).colwise().norm().minCoeff();
}

// The centre of a sphere against the hand's palm side: from the palm centre (wrist and
// the four MCP keypoints) along the palm's normal, towards the fingertips, the first
// point whose nearest hand vertex is `distance` away (bisection).
Eigen::Vector3d CentreAgainstPalm(const Eigen::Matrix3Xd& vertices,
                                  const std::array<Eigen::Vector3d, kNumHandKeypoints>& p,
                                  double distance) {
  const Eigen::Vector3d palm = (p[0] + p[5] + p[9] + p[13] + p[17]) / 5.0;
  Eigen::Vector3d normal = (p[5] - p[0]).cross(p[17] - p[0]).normalized();
  const Eigen::Vector3d tips = (p[4] + p[8] + p[12] + p[16] + p[20]) / 5.0;
  if (normal.dot(tips - palm) < 0.0) normal = -normal;
  // The nearest vertex grows from inside the hand to far away along the normal.
  double inside = 0.0, outside = 0.3;
  for (int i = 0; i < 40; ++i) {
    const double t = 0.5 * (inside + outside);
    (NearestVertex(vertices, palm + t * normal) < distance ? inside : outside) = t;
  }
  return palm + outside * normal;
}

constexpr int kGraspFingers = 5;  // MANO's joint groups: index, middle, pinky, ring, thumb

// Finger g's joints are MANO joints 1 + 3 g .. 3 + 3 g, its hand-pose values 9 g .. 9 g + 8.
int FingerOfJoint(int joint) { return joint == 0 ? -1 : (joint - 1) / 3; }

}  // namespace

HeldObject PlaceHeldObject(
    double radius, const std::vector<Eigen::Matrix3Xd>& vertices,
    const std::vector<std::array<Eigen::Vector3d, kNumHandKeypoints>>& keypoints,
    const std::vector<Eigen::Matrix3d>& rotations) {
  HeldObject object;
  object.mesh = SphereMesh(radius, 16, 32);
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    Rigid3d pose;
    pose.rotation = Eigen::Quaterniond(rotations[k]);
    pose.translation = CentreAgainstPalm(vertices[k], keypoints[k], radius);
    object.rig_from_object.push_back(pose);
  }
  return object;
}

namespace {

struct Grasp {
  HeldObject object;
  MeshHandMotion motion;
  int tips_touching = 0;  // fingertip vertices within kTipTouchM of the sphere
};

constexpr double kTipTouchM = 0.0005;

Grasp GraspWithGap(const GraspOptions& options, double palm_gap_m, const HandMeshModel& model,
                   const MeshHandMotion& input) {
  Grasp out;
  out.motion = input;
  MeshHandMotion* motion = &out.motion;
  const HandMeshArrays& a = model.arrays();
  const Eigen::VectorXd closing = a.pca_components.row(0).transpose();
  // The vertices each finger's joints skin.
  std::array<std::vector<int>, kGraspFingers> finger_vertices;
  for (int v = 0; v < a.num_vertices(); ++v) {
    std::array<bool, kGraspFingers> skinned{};
    for (int j = 1; j < kMeshJoints; ++j) skinned[FingerOfJoint(j)] |= a.skinning_weights(j, v) > 0.0;
    for (int g = 0; g < kGraspFingers; ++g)
      if (skinned[g]) finger_vertices[g].push_back(v);
  }
  HeldObject& object = out.object;
  object.mesh = SphereMesh(options.radius, 16, 32);
  for (std::size_t k = 0; k < motion->parameters.size(); ++k) {
    HandMeshParameters& p = motion->parameters[k];
    const Eigen::VectorXd others = p.hand_pose - motion->closure[k] * closing;
    // Every finger at coefficient c[g] of the closing synergy.
    const auto posed = [&](const std::array<double, kGraspFingers>& c) {
      HandMeshParameters q = p;
      q.hand_pose = others;
      for (int g = 0; g < kGraspFingers; ++g)
        q.hand_pose.segment(9 * g, 9) += c[g] * closing.segment(9 * g, 9);
      return PoseHandMesh(model, HandPoseSpace{}, q);
    };
    std::array<double, kGraspFingers> lo, hi;
    lo.fill(options.open_closure);
    const PosedHandMesh open = posed(lo);
    const Eigen::Vector3d centre =
        CentreAgainstPalm(open.vertices, open.keypoints, options.radius + palm_gap_m);
    const auto touches = [&](const PosedHandMesh& mesh, int g) {
      for (const int v : finger_vertices[g])
        if ((mesh.vertices.col(v) - centre).norm() < options.radius) return true;
      return false;
    };
    // Close in steps until a finger's vertex is inside, then bisect its last step; all
    // fingers at once (each finger's coefficient moves only its own vertices).
    constexpr double kStep = 0.1;
    std::array<bool, kGraspFingers> closing_on{};
    closing_on.fill(true);
    hi = lo;
    for (double c = options.open_closure + kStep; c <= options.max_closure + 1e-12; c += kStep) {
      std::array<double, kGraspFingers> next;
      for (int g = 0; g < kGraspFingers; ++g) next[g] = closing_on[g] ? c : lo[g];
      const PosedHandMesh mesh = posed(next);
      bool any = false;
      for (int g = 0; g < kGraspFingers; ++g) {
        if (!closing_on[g]) continue;
        if (touches(mesh, g)) {
          closing_on[g] = false;
          lo[g] = hi[g];
          hi[g] = next[g];
        } else {
          hi[g] = next[g];
          any = true;
        }
      }
      if (!any) break;
    }
    // Fingers still closing reached max_closure: they stay there (lo = hi).
    for (int g = 0; g < kGraspFingers; ++g)
      if (closing_on[g]) lo[g] = hi[g];
    for (int i = 0; i < 20; ++i) {
      std::array<double, kGraspFingers> mid;
      for (int g = 0; g < kGraspFingers; ++g) mid[g] = 0.5 * (lo[g] + hi[g]);
      const PosedHandMesh mesh = posed(mid);
      for (int g = 0; g < kGraspFingers; ++g) (touches(mesh, g) ? hi[g] : lo[g]) = mid[g];
    }
    const PosedHandMesh grasp = posed(lo);
    p.hand_pose = others;
    for (int g = 0; g < kGraspFingers; ++g)
      p.hand_pose.segment(9 * g, 9) += lo[g] * closing.segment(9 * g, 9);
    motion->keypoints[k] = grasp.keypoints;
    for (const int v : a.tip_vertices)
      out.tips_touching += (grasp.vertices.col(v) - centre).norm() - options.radius <= kTipTouchM;
    Rigid3d pose;
    pose.rotation = Eigen::Quaterniond(RotationFromAngleAxis(p.global_rotation));
    pose.translation = centre;
    object.rig_from_object.push_back(pose);
  }
  return out;
}

}  // namespace

HeldObject GraspHeldObject(const GraspOptions& options, const HandMeshModel& model,
                           MeshHandMotion* motion) {
  std::vector<double> gaps = {options.palm_gap_m};
  if (options.palm_gap_m < 0.0) {
    gaps.clear();
    for (int i = 0; i <= 8; ++i) gaps.push_back(0.005 * i);
  }
  std::optional<Grasp> best;
  for (const double gap : gaps) {
    Grasp grasp = GraspWithGap(options, gap, model, *motion);
    if (!best || grasp.tips_touching > best->tips_touching) best = std::move(grasp);
  }
  *motion = std::move(best->motion);
  return std::move(best->object);
}

}  // namespace hoikit
