#include "hoikit/registration/global_registration.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/geometry/procrustes.h"

namespace hoikit {
namespace {

// Mean and principal axes (columns, right-handed, largest variance first) of a second
// moment matrix and mean.
struct Axes {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

Axes FromMoments(const Eigen::Vector3d& mean, const Eigen::Matrix3d& second_moment) {
  const Eigen::Matrix3d covariance = second_moment - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Axes out;
  out.mean = mean;
  for (int k = 0; k < 3; ++k) out.axes.col(k) = eigen.eigenvectors().col(2 - k);
  if (out.axes.determinant() < 0.0) out.axes.col(2) *= -1.0;
  return out;
}

// Area-weighted moments of the surface: a triangle (a, b, c) of area A has
// integral of x dA = A (a + b + c) / 3 and of x x^T dA = A / 12 (a a^T + b b^T + c c^T
// + s s^T), s = a + b + c.
Axes SurfaceAxes(const TriangleMesh& mesh) {
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  double area = 0.0;
  for (int f = 0; f < mesh.faces.cols(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d s = a + b + c;
    first += A * s / 3.0;
    second += A / 12.0 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    area += A;
  }
  if (!(area > 0.0)) ThrowBadInput("the object mesh has no area");
  return FromMoments(first / area, second / area);
}

Axes PointAxes(const Eigen::Matrix3Xd& points) {
  const Eigen::Vector3d mean = points.rowwise().mean();
  return FromMoments(mean, points * points.transpose() / points.cols());
}

// The 24 signed permutation matrices with determinant +1.
std::vector<Eigen::Matrix3d> ProperSignedPermutations() {
  std::vector<Eigen::Matrix3d> out;
  std::array<int, 3> order = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) p(order[k], k) = (signs >> k & 1) ? -1.0 : 1.0;
      if (p.determinant() > 0.0) out.push_back(p);
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return out;
}

// The object's origin in the body frame: where the object is, the frame the errors
// are compared in.
Eigen::Vector3d ObjectOrigin(const Rigid3d& object_from_body) {
  return object_from_body.Inverse().translation;
}

bool SameMinimum(const Rigid3d& a, const Rigid3d& b, const GlobalRegistrationOptions& o) {
  return RotationDistance(a, b) <= o.distinct_rotation &&
         (ObjectOrigin(a) - ObjectOrigin(b)).norm() <= o.distinct_translation;
}

// ICP from `start`: each marker matched to the nearest vertex moved out by the marker
// radius along its normal, the rigid fit by Kabsch, until the matches stop changing.
// Every marker is used (the start can be centimetres off); vertices rather than the
// surface because the KD-tree alone answers in ~1 us. Closer than the vertex spacing
// it is RegisterObject's job.
Rigid3d SurfaceIcp(const MeshSurface& surface, const Eigen::Matrix3Xd& markers_in_body,
                   const Rigid3d& start, double marker_radius, int iterations) {
  AlignmentOptions rigid;
  rigid.estimate_scale = false;
  const TriangleMesh& mesh = surface.mesh();
  Rigid3d pose = start;
  Eigen::Matrix3Xd target(3, markers_in_body.cols());
  std::vector<int> matches(markers_in_body.cols(), -1);
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    for (int k = 0; k < markers_in_body.cols(); ++k) {
      const int v = surface.NearestVertex(pose * Eigen::Vector3d(markers_in_body.col(k)));
      changed |= v != matches[k];
      matches[k] = v;
      target.col(k) = mesh.vertices.col(v) + marker_radius * surface.vertex_normals().col(v);
    }
    if (!changed) break;
    const std::optional<Sim3d> fit = AlignPoints(markers_in_body, target, rigid);
    if (!fit) break;
    pose = Rigid3d(fit->rotation, fit->translation);
  }
  return pose;
}

// Adds `fit` to the distinct minima, or replaces the same minimum when it scores better.
void AddMinimum(ObjectRegistration fit, const ObjectRegistrationOptions& local,
                const GlobalRegistrationOptions& options,
                std::vector<ObjectRegistration>* minima, std::vector<double>* scores) {
  const double score = GatedScore(fit, local);
  const auto same = std::find_if(minima->begin(), minima->end(), [&](const auto& m) {
    return SameMinimum(m.object_from_body, fit.object_from_body, options);
  });
  if (same == minima->end()) {
    minima->push_back(std::move(fit));
    scores->push_back(score);
  } else if (score < (*scores)[same - minima->begin()]) {
    *same = std::move(fit);
    (*scores)[same - minima->begin()] = score;
  }
}

}  // namespace

void GlobalRegistrationOptions::Check() const {
  local.Check();
  if (!(distinct_rotation > 0.0)) ThrowUsage("distinct_rotation must be > 0 radians");
  if (!(distinct_translation > 0.0)) ThrowUsage("distinct_translation must be > 0 metres");
  if (!(ambiguity_chi2 > 0.0)) ThrowUsage("ambiguity_chi2 must be > 0");
  if (turns_per_axis < 0) ThrowUsage("turns_per_axis must be >= 0");
  if (icp_iterations < 1) ThrowUsage("icp_iterations must be >= 1");
  if (refined_minima < 1) ThrowUsage("refined_minima must be >= 1");
  if (max_refinements < refined_minima) {
    ThrowUsage("max_refinements must be >= refined_minima");
  }
  if (polished_minima < 1) ThrowUsage("polished_minima must be >= 1");
}

std::vector<Rigid3d> PrincipalAxisStarts(const TriangleMesh& mesh,
                                         const Eigen::Matrix3Xd& markers_in_body,
                                         int turns_per_axis) {
  const Axes object = SurfaceAxes(mesh);
  const Axes markers = PointAxes(markers_in_body);
  // Turns about the object's axes (through its centroid) between the matched ones.
  std::vector<Eigen::Matrix3d> turns = {Eigen::Matrix3d::Identity()};
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 1; k <= turns_per_axis; ++k) {
      const double angle = std::numbers::pi / 2.0 * k / (turns_per_axis + 1);
      for (const double sign : {1.0, -1.0}) {
        turns.push_back(Eigen::AngleAxisd(sign * angle, object.axes.col(axis)).toRotationMatrix());
      }
    }
  }
  std::vector<Rigid3d> starts;
  for (const Eigen::Matrix3d& p : ProperSignedPermutations()) {
    for (const Eigen::Matrix3d& turn : turns) {
      const Eigen::Matrix3d rotation = turn * object.axes * p * markers.axes.transpose();
      starts.emplace_back(rotation, object.mean - rotation * markers.mean);
    }
  }
  return starts;
}

double GatedScore(const ObjectRegistration& fit, const ObjectRegistrationOptions& options) {
  double score = 0.0;
  for (const MarkerFit& marker : fit.markers) {
    const double r = MarkerResidualValue(marker.signed_distance, options.inside_weight);
    score += std::min(r * r, options.alpha * options.alpha);
  }
  return score;
}

GlobalRegistration RegisterObjectGlobally(const MeshSurface& surface,
                                          const Eigen::Matrix3Xd& markers_in_body,
                                          const GlobalRegistrationOptions& options) {
  options.Check();
  const ObjectRegistrationOptions& local = options.local;
  if (!surface.closed()) {
    ThrowBadInput("the object mesh is not closed: the penetration term needs an inside");
  }
  if (!markers_in_body.allFinite()) ThrowBadInput("a marker position is not finite");
  if (markers_in_body.cols() < local.min_markers) {
    ThrowBadInput("only " + std::to_string(markers_in_body.cols()) + " markers; at least " +
                  std::to_string(local.min_markers) + " are needed");
  }
  GlobalRegistration out;
  // Coarse: ICP from every start, the distinct results kept with their score.
  std::vector<Rigid3d> coarse;
  std::vector<double> coarse_scores;
  for (const Rigid3d& start :
       PrincipalAxisStarts(surface.mesh(), markers_in_body, options.turns_per_axis)) {
    ++out.starts;
    const Rigid3d pose = SurfaceIcp(surface, markers_in_body, start, local.marker_radius,
                                    options.icp_iterations);
    ObjectRegistration probe;
    probe.markers = FitMarkers(surface, markers_in_body, pose, local.alpha, local.marker_radius);
    if (CountUsed(probe.markers) < local.min_markers) continue;
    const double score = GatedScore(probe, local);
    const auto same = std::find_if(coarse.begin(), coarse.end(), [&](const Rigid3d& c) {
      return SameMinimum(c, pose, options);
    });
    if (same == coarse.end()) {
      coarse.push_back(pose);
      coarse_scores.push_back(score);
    } else if (score < coarse_scores[same - coarse.begin()]) {
      *same = pose;
      coarse_scores[same - coarse.begin()] = score;
    }
  }
  // Screen: a short gated solve from the coarse poses, best first. Vertex-ICP ends of
  // one basin scatter by more than distinct_rotation (the vertex spacing), so the best
  // coarse poses can all be copies of a few basins: count the distinct screened minima,
  // not the coarse poses screened.
  std::vector<std::size_t> coarse_order(coarse.size());
  std::iota(coarse_order.begin(), coarse_order.end(), 0);
  std::sort(coarse_order.begin(), coarse_order.end(),
            [&](auto a, auto b) { return coarse_scores[a] < coarse_scores[b]; });
  ObjectRegistrationOptions screen = local;
  screen.max_rounds = std::min(local.max_rounds, 3);
  screen.max_iterations = std::min(local.max_iterations, 10);
  std::vector<ObjectRegistration> screened;
  std::vector<double> screened_scores;
  int refined = 0;
  for (const std::size_t c : coarse_order) {
    if (static_cast<int>(screened.size()) >= options.refined_minima ||
        refined >= options.max_refinements) {
      break;
    }
    ++refined;
    AddMinimum(RegisterObject(surface, markers_in_body, coarse[c], screen), local, options,
               &screened, &screened_scores);
  }
  // Polish: the polished_minima best screened minima solved to convergence.
  std::vector<std::size_t> screened_order(screened.size());
  std::iota(screened_order.begin(), screened_order.end(), 0);
  std::sort(screened_order.begin(), screened_order.end(),
            [&](auto a, auto b) { return screened_scores[a] < screened_scores[b]; });
  if (screened_order.size() > static_cast<std::size_t>(options.polished_minima)) {
    screened_order.resize(options.polished_minima);
  }
  std::vector<ObjectRegistration> minima;
  std::vector<double> scores;
  for (const std::size_t c : screened_order) {
    AddMinimum(RegisterObject(surface, markers_in_body, screened[c].object_from_body, local),
               local, options, &minima, &scores);
  }
  if (minima.empty()) {
    std::ostringstream what;
    what << "no start keeps " << local.min_markers << " markers within alpha = "
         << local.alpha * 1e3 << " mm of the surface: are the markers on this object?";
    ThrowBadInput(what.str());
  }
  std::vector<std::size_t> order(minima.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return scores[a] < scores[b]; });
  out.minima = static_cast<int>(minima.size());
  out.best = minima[order[0]];
  out.score = scores[order[0]];
  const int dof = std::max(1, out.best.used_markers - 6);
  const double variance = std::max(out.score / dof, 1e-10);
  // Minima within three of the best's 1 sigma of it are the same pose, found twice.
  GlobalRegistrationOptions wide = options;
  if (out.best.determined) {
    wide.distinct_rotation = std::max(options.distinct_rotation, 3.0 * out.best.rotation_sigma);
    wide.distinct_translation =
        std::max(options.distinct_translation, 3.0 * out.best.translation_sigma);
  }
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (SameMinimum(minima[order[i]].object_from_body, out.best.object_from_body, wide)) {
      continue;
    }
    if (scores[order[i]] - out.score < options.ambiguity_chi2 * variance) {
      out.alternatives.push_back(minima[order[i]]);
      out.alternative_scores.push_back(scores[order[i]]);
    }
  }
  return out;
}

}  // namespace hoikit
