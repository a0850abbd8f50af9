#include "hoikit/hand/standin_hand_mesh.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <numeric>
#include <utility>

#include "hoikit/hand/finger_keypoints.h"

namespace hoikit {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Palm ring columns, counter-clockwise about +y (distal): dorsal d0..d12 from the
// radial to the ulnar side, the ulnar side u, palmar p12..p0 back, the radial side r.
constexpr int kPalmColumns = 28;
constexpr int Dorsal(int i) { return i; }
constexpr int kUlnar = 13;
constexpr int Palmar(int i) { return 26 - i; }
constexpr int kRadial = 27;


StandInVertexRole Bone(int joint) {
  StandInVertexRole role;
  role.joints = {joint, -1, -1};
  role.weights = {1.0, 0.0, 0.0};
  return role;
}

StandInVertexRole Blend(int a, int b, double weight_b, int bulge_joint = -1) {
  StandInVertexRole role;
  role.joints = {a, b, -1};
  role.weights = {1.0 - weight_b, weight_b, 0.0};
  role.bulge_joint = bulge_joint;
  return role;
}

class Builder {
 public:
  int Add(const Eigen::Vector3d& p, const StandInVertexRole& role) {
    mesh_.vertices.push_back(p);
    mesh_.roles.push_back(role);
    return static_cast<int>(mesh_.vertices.size()) - 1;
  }
  void Triangle(int a, int b, int c) { mesh_.faces.emplace_back(a, b, c); }
  void Quad(int a0, int a1, int b1, int b0) {  // a: proximal, b: distal ring
    Triangle(a0, a1, b1);
    Triangle(a0, b1, b0);
  }
  // The band between two rings, both counter-clockwise about the distal direction,
  // their first vertices roughly aligned: each ring advances in proportion to its
  // size, so the topology does not depend on the positions.
  void Band(const std::vector<int>& proximal, const std::vector<int>& distal) {
    const int n = static_cast<int>(proximal.size());
    const int m = static_cast<int>(distal.size());
    int i = 0, j = 0;
    while (i < n || j < m) {
      if (j == m || (i < n && (i + 1) * m <= (j + 1) * n)) {
        Triangle(proximal[i], proximal[(i + 1) % n], distal[j % m]);
        ++i;
      } else {
        Triangle(proximal[i % n], distal[(j + 1) % m], distal[j]);
        ++j;
      }
    }
  }
  void TipFan(const std::vector<int>& ring, int tip) {
    const int n = static_cast<int>(ring.size());
    for (int i = 0; i < n; ++i) Triangle(ring[i], ring[(i + 1) % n], tip);
  }
  void ProximalCap(int centre, const std::vector<int>& ring) {
    const int n = static_cast<int>(ring.size());
    for (int i = 0; i < n; ++i) Triangle(centre, ring[(i + 1) % n], ring[i]);
  }
  void Regress(int joint, const std::vector<int>& vertices) {
    for (int v : vertices) {
      mesh_.regressor[joint].emplace_back(v, 1.0 / static_cast<double>(vertices.size()));
    }
  }
  StandInMesh& mesh() { return mesh_; }

 private:
  StandInMesh mesh_;
};

// A point of finger f's ring around `centre`: lateral radius a, dorsal-palmar b.
Eigen::Vector3d RingPoint(const StandInFrames& frames, int f,
                          const Eigen::Vector3d& centre, double a, double b,
                          double angle_deg) {
  return centre + a * std::cos(angle_deg * kDegree) * frames.first[f] +
         b * std::sin(angle_deg * kDegree) * frames.second[f];
}

// The knuckle ring: for each finger its part of the 28 palm columns, by angle about
// the finger (0 = radial, 90 = dorsal); the vertices between two fingers (web) are
// the mean of both fingers' points. Returns the columns' positions and roles.
void KnuckleRing(const StandInGeometry& g, const StandInFrames& frames,
                 std::array<Eigen::Vector3d, kPalmColumns>* position,
                 std::array<StandInVertexRole, kPalmColumns>* role,
                 std::array<std::vector<int>, 5>* finger_columns) {
  std::array<int, kPalmColumns> shared{};
  for (auto& p : *position) p.setZero();
  for (int f = 1; f <= 4; ++f) {
    const int c0 = 3 * (f - 1);
    std::vector<std::pair<int, double>> columns = {
        {Dorsal(c0), 22.5},      {Dorsal(c0 + 1), 67.5},  {Dorsal(c0 + 2), 112.5},
        {Dorsal(c0 + 3), 157.5}, {Palmar(c0 + 3), 202.5}, {Palmar(c0 + 2), 247.5},
        {Palmar(c0 + 1), 292.5}, {Palmar(c0), 337.5}};
    if (f == 1) {  // the index finger owns the radial side
      columns[0].second = 33.75;
      columns[7].second = 326.25;
      columns.insert(columns.begin(), {kRadial, 0.0});
    }
    if (f == 4) {  // the pinky owns the ulnar side
      columns[3].second = 146.25;
      columns[4].second = 213.75;
      columns.insert(columns.begin() + 4, {kUlnar, 180.0});
    }
    const Eigen::Vector3d& mcp = g.joints[kFingerBaseKeypoint[f]];
    for (const auto& [column, angle] : columns) {
      (*position)[column] += RingPoint(frames, f, mcp, g.knuckle_half_width,
                                       g.knuckle_half_thickness, angle);
      ++shared[column];
      (*finger_columns)[f].push_back(column);
    }
  }
  for (int c = 0; c < kPalmColumns; ++c) {
    (*position)[c] /= shared[c];
    (*role)[c] = Blend(0, -1, 0.0);
  }
  for (int f = 1; f <= 4; ++f) {
    const int mcp_joint = kManoJointsOfFinger[f][0];
    for (int c : (*finger_columns)[f]) {
      StandInVertexRole& r = (*role)[c];
      if (shared[c] == 1) {
        r = Blend(0, mcp_joint, 0.5, mcp_joint);
      } else {  // web: half the wrist, a quarter each finger
        r.joints[r.joints[1] < 0 ? 1 : 2] = mcp_joint;
        r.weights = {0.5, 0.25, 0.25};
      }
    }
  }
}

// The wrist section: an ellipse about the wrist joint, symmetric in x and z, so its
// centroid is the wrist.
Eigen::Vector3d WristPoint(const StandInGeometry& g, int column) {
  double psi_deg = 0.0;  // about +y, 0 = radial, 90 = dorsal
  if (column <= 12) psi_deg = 180.0 * (column + 1) / 14.0;
  if (column == kUlnar) psi_deg = 180.0;
  if (column >= 14 && column <= 26) psi_deg = 360.0 - 180.0 * (27 - column) / 14.0;
  return {g.wrist_half_width * std::cos(psi_deg * kDegree), 0.0,
          -g.wrist_half_thickness * std::sin(psi_deg * kDegree)};
}

}  // namespace

std::vector<std::pair<int, double>> EnclosingTetrahedron(
    const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& target) {
  std::vector<int> order(vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return (vertices[a] - target).squaredNorm() < (vertices[b] - target).squaredNorm();
  });
  order.resize(std::min<std::size_t>(order.size(), 24));
  const int n = static_cast<int>(order.size());
  double best = 0.0;
  std::vector<std::pair<int, double>> result;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        for (int d = c + 1; d < n; ++d) {
          const int ids[4] = {order[a], order[b], order[c], order[d]};
          Eigen::Matrix4d m;
          for (int k = 0; k < 4; ++k) m.col(k) << vertices[ids[k]], 1.0;
          if (std::abs(m.determinant()) < 1e-12) continue;
          const Eigen::Vector4d w = m.partialPivLu().solve(
              Eigen::Vector4d(target.x(), target.y(), target.z(), 1.0));
          if (w.minCoeff() > best) {
            best = w.minCoeff();
            result.clear();
            for (int k = 0; k < 4; ++k) result.emplace_back(ids[k], w(k));
          }
        }
      }
    }
  }
  assert(!result.empty() && "the thumb CMC lies outside every nearby tetrahedron");
  return result;
}

StandInFrames StandInFramesOf(const StandInGeometry& g) {
  StandInFrames frames;
  for (int f = 0; f < 5; ++f) {
    const Eigen::Vector3d d =
        (g.joints[kFingerBaseKeypoint[f] + 3] - g.joints[kFingerBaseKeypoint[f]]).normalized();
    frames.distal[f] = d;
    if (f == 0) {  // the thumb: first axis towards the fingers (+y)
      const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
      frames.first[f] = (y - y.dot(d) * d).normalized();
    } else {  // the fingers: first axis radial, second dorsal
      frames.first[f] = d.cross(Eigen::Vector3d::UnitZ()).normalized();
    }
    frames.second[f] = d.cross(frames.first[f]);
  }
  return frames;
}

StandInMesh BuildStandInMesh(const StandInGeometry& g, const StandInFrames& frames) {
  Builder b;
  std::array<Eigen::Vector3d, kPalmColumns> knuckle;
  std::array<StandInVertexRole, kPalmColumns> knuckle_role;
  std::array<std::vector<int>, 5> finger_columns;
  KnuckleRing(g, frames, &knuckle, &knuckle_role, &finger_columns);

  // Palm rings: stump (0), wrist (1), three between the wrist and the knuckles (2-4)
  // at fractions of the way, the knuckles (5). The third ring has no radial vertex:
  // the thumb's port.
  constexpr double kStation[3] = {0.18, 0.38, 0.62};
  std::array<std::vector<int>, 6> palm;
  const int cap = b.Add({0.0, -0.75 * g.wrist_half_width, 0.0}, Bone(0));
  for (int s = 0; s < 6; ++s) {
    for (int c = 0; c < kPalmColumns; ++c) {
      const Eigen::Vector3d wrist = WristPoint(g, c);
      Eigen::Vector3d p;
      StandInVertexRole role = Bone(0);
      if (s == 0) {
        p = 0.92 * wrist + Eigen::Vector3d(0.0, -0.6 * g.wrist_half_width, 0.0);
      } else if (s == 1) {
        p = wrist;
      } else if (s < 5) {
        const double t = kStation[s - 2];
        p = (1.0 - t) * wrist + t * knuckle[c];
        if (c == Dorsal(0) || c == Palmar(0) || c == kRadial) {
          role = Blend(0, kManoJointsOfFinger[0][0], 0.3);
        }
      } else {
        p = knuckle[c];
        role = knuckle_role[c];
      }
      palm[s].push_back(s == 3 && c == kRadial ? -1 : b.Add(p, role));
    }
  }
  b.ProximalCap(cap, palm[0]);
  for (int s = 0; s + 1 < 6; ++s) {
    for (int c = 0; c < kPalmColumns; ++c) {
      const bool port = (s == 2 || s == 3) && (c == Palmar(0) || c == kRadial);
      if (port) continue;
      const int c1 = (c + 1) % kPalmColumns;
      b.Quad(palm[s][c], palm[s][c1], palm[s + 1][c1], palm[s + 1][c]);
    }
  }
  b.Regress(0, palm[1]);

  for (int f = 0; f < 5; ++f) {
    const int* joint = kManoJointsOfFinger[f];
    const int k = kFingerBaseKeypoint[f];
    const Eigen::Vector3d& base = g.joints[k];
    const Eigen::Vector3d& middle = g.joints[k + 1];
    const Eigen::Vector3d& distal = g.joints[k + 2];
    const Eigen::Vector3d& tip = g.joints[k + 3];
    std::vector<int> first_ring;
    if (f == 0) {
      first_ring = {palm[4][kRadial],   palm[4][Palmar(0)], palm[3][Palmar(0)],
                    palm[2][Palmar(0)], palm[2][kRadial],   palm[2][Dorsal(0)],
                    palm[3][Dorsal(0)], palm[4][Dorsal(0)]};
    } else {
      for (int c : finger_columns[f]) first_ring.push_back(palm[5][c]);
      const int c0 = 3 * (f - 1);
      b.Regress(joint[0], {palm[5][Dorsal(c0 + 1)], palm[5][Dorsal(c0 + 2)],
                           palm[5][Palmar(c0 + 2)], palm[5][Palmar(c0 + 1)]});
    }
    // Rings: centre, radius (of the finger's base radius), role.
    const double r = g.finger_radius[f];
    struct RingSpec {
      Eigen::Vector3d centre;
      double radius;
      StandInVertexRole role;
    };
    const RingSpec rings[6] = {
        {f == 0 ? base + 0.45 * (middle - base) : base + 0.5 * (middle - base),
         f == 0 ? 1.15 * r : 0.95 * r, Bone(joint[0])},
        {middle, f == 0 ? r : 0.88 * r, Blend(joint[0], joint[1], 0.5, joint[1])},
        {middle + 0.5 * (distal - middle), f == 0 ? 0.95 * r : 0.84 * r, Bone(joint[1])},
        {distal, f == 0 ? 0.9 * r : 0.8 * r, Blend(joint[1], joint[2], 0.5, joint[2])},
        {distal + 0.5 * (tip - distal), f == 0 ? 0.85 * r : 0.76 * r, Bone(joint[2])},
        {distal + 0.86 * (tip - distal), f == 0 ? 0.6 * r : 0.55 * r, Bone(joint[2])}};
    std::vector<int> previous = first_ring;
    for (int i = 0; i < 6; ++i) {
      std::vector<int> ring;
      for (int a = 0; a < 8; ++a) {
        const double angle = (f == 0 ? 0.0 : 22.5) + 45.0 * a;
        ring.push_back(b.Add(RingPoint(frames, f, rings[i].centre, rings[i].radius,
                                       g.thickness * rings[i].radius, angle),
                             rings[i].role));
      }
      b.Band(previous, ring);
      if (i == 1) b.Regress(joint[1], ring);
      if (i == 3) b.Regress(joint[2], ring);
      previous = std::move(ring);
    }
    const int tip_vertex = b.Add(tip, Bone(joint[2]));
    b.TipFan(previous, tip_vertex);
    b.mesh().tip_vertices[f] = tip_vertex;
  }
  return std::move(b.mesh());
}

}  // namespace hoikit
