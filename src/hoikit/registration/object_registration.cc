#include "hoikit/registration/object_registration.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/geometry/pose_block.h"

namespace hoikit {
namespace {

inline double Value(double x) { return x; }
template <typename Jet>
double Value(const Jet& x) {
  return x.a;
}

// One marker's loss residual: s (outside) or 2s (inside), s = signed distance of
// object_from_body * q to the surface less the marker radius. The nearest point c and
// the gradient direction n come from the current value; s = n.(x - c) - radius then
// carries the exact derivative n.
struct MarkerResidual {
  const MeshSurface* surface;
  Eigen::Vector3d in_body;
  double marker_radius;
  double inside_weight;

  template <typename T>
  bool operator()(const T* q, const T* t, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> rotation(q);
    const Eigen::Matrix<T, 3, 1> x =
        rotation * in_body.cast<T>() + Eigen::Map<const Eigen::Matrix<T, 3, 1>>(t);
    const Eigen::Vector3d value(Value(x[0]), Value(x[1]), Value(x[2]));
    const SurfacePoint nearest = surface->Closest(value);
    const T s = nearest.direction.cast<T>().dot(x - nearest.point.cast<T>()) -
                T(marker_radius);
    residual[0] = Value(s) >= 0.0 ? s : T(inside_weight) * s;
    return true;
  }
};

std::string NearestDistances(const std::vector<MarkerFit>& fits) {
  std::vector<double> d;
  for (const MarkerFit& fit : fits) d.push_back(std::abs(fit.signed_distance));
  std::sort(d.begin(), d.end());
  std::ostringstream out;
  out << "nearest |distance| to the surface:";
  for (std::size_t i = 0; i < std::min<std::size_t>(d.size(), 4); ++i) {
    out << ' ' << d[i] * 1e3 << " mm";
  }
  return out.str();
}

}  // namespace

void ObjectRegistrationOptions::Check() const {
  if (!(alpha > 0.0)) ThrowUsage("alpha must be > 0 metres");
  if (!(marker_radius >= 0.0)) ThrowUsage("marker_radius must be >= 0 metres");
  if (!(inside_weight >= 1.0)) ThrowUsage("inside_weight must be >= 1");
  if (min_markers < 3) ThrowUsage("min_markers must be >= 3");
  if (max_rounds < 1) ThrowUsage("max_rounds must be >= 1");
  if (max_iterations < 1) ThrowUsage("max_iterations must be >= 1");
  if (adam_steps < 1) ThrowUsage("adam_steps must be >= 1");
  if (!(adam_learning_rate > 0.0)) ThrowUsage("adam_learning_rate must be > 0");
  if (!(min_condition > 0.0 && min_condition < 1.0)) {
    ThrowUsage("min_condition must be in (0, 1)");
  }
}

void CheckRegistrationInputs(const MeshSurface& surface,
                             const Eigen::Matrix3Xd& markers_in_body,
                             const Rigid3d& object_from_body_init,
                             const ObjectRegistrationOptions& options) {
  options.Check();
  if (!surface.closed()) {
    ThrowBadInput("the object mesh is not closed: the penetration term needs an inside");
  }
  if (!markers_in_body.allFinite()) ThrowBadInput("a marker position is not finite");
  const std::vector<MarkerFit> fits =
      FitMarkers(surface, markers_in_body, object_from_body_init, options.alpha,
                 options.marker_radius);
  const int used = CountUsed(fits);
  if (used < options.min_markers) {
    std::ostringstream what;
    what << "only " << used << " of " << fits.size() << " markers are within alpha = "
         << options.alpha * 1e3 << " mm of the surface at the initial pose ("
         << NearestDistances(fits) << "); at least " << options.min_markers
         << " are needed";
    ThrowBadInput(what.str());
  }
}

ObjectRegistration RegisterObject(const MeshSurface& surface,
                                  const Eigen::Matrix3Xd& markers_in_body,
                                  const Rigid3d& object_from_body_init,
                                  const ObjectRegistrationOptions& options) {
  CheckRegistrationInputs(surface, markers_in_body, object_from_body_init, options);
  ObjectRegistration result;
  result.object_from_body = object_from_body_init;
  result.markers = FitMarkers(surface, markers_in_body, result.object_from_body,
                              options.alpha, options.marker_radius);
  for (int round = 0; round < options.max_rounds; ++round) {
    PoseBlock block(result.object_from_body);
    ceres::Problem problem;
    for (int k = 0; k < markers_in_body.cols(); ++k) {
      if (!result.markers[k].used) continue;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<MarkerResidual, 1, 4, 3>(new MarkerResidual{
              &surface, markers_in_body.col(k), options.marker_radius, options.inside_weight}),
          nullptr, block.q, block.t);
    }
    problem.SetManifold(block.q, new ceres::EigenQuaternionManifold);
    ceres::Solver::Options solver;
    solver.max_num_iterations = options.max_iterations;
    solver.function_tolerance = 1e-14;
    solver.parameter_tolerance = 1e-14;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    result.iterations += static_cast<int>(summary.iterations.size());
    result.rounds = round + 1;
    result.object_from_body = block.ToRigid3d();
    std::vector<MarkerFit> fits = FitMarkers(surface, markers_in_body,
                                             result.object_from_body, options.alpha,
                                             options.marker_radius);
    bool same = true;
    for (std::size_t k = 0; k < fits.size(); ++k) same &= fits[k].used == result.markers[k].used;
    result.markers = std::move(fits);
    if (same) break;
  }
  result.objective = RegistrationObjective(result.markers);
  result.used_markers = CountUsed(result.markers);
  AssessRegistration(surface, options, &result);
  return result;
}

void AssessRegistration(const MeshSurface& surface, const ObjectRegistrationOptions& options,
                        ObjectRegistration* result) {
  // Rows d s / d(rotation about the object origin, translation), object frame.
  std::vector<Eigen::Matrix<double, 1, 6>> rows;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double sum_squares = 0.0;
  for (const MarkerFit& fit : result->markers) {
    if (!fit.used) continue;
    const Eigen::Vector3d n = surface.Closest(fit.in_object).direction;
    const double w = fit.signed_distance >= 0.0 ? 1.0 : options.inside_weight;
    Eigen::Matrix<double, 1, 6> row;
    row << w * fit.in_object.cross(n).transpose(), w * n.transpose();
    rows.push_back(row);
    centroid += fit.in_object;
    sum_squares += std::pow(w * fit.signed_distance, 2);
  }
  const int m = static_cast<int>(rows.size());
  result->determined = false;
  if (m < 6) {
    result->undetermined_reason = "only " + std::to_string(m) +
                                  " markers are within alpha: a pose has 6 degrees of "
                                  "freedom and each marker fixes at most one";
    return;
  }
  centroid /= m;
  double spread = 0.0;
  for (const MarkerFit& fit : result->markers) {
    if (fit.used) spread += (fit.in_object - centroid).squaredNorm();
  }
  spread = std::sqrt(spread / m);
  // Scale the rotation columns by the spread so both blocks are in metres.
  Eigen::Matrix<double, 6, 6> scale = Eigen::Matrix<double, 6, 6>::Identity();
  scale.topLeftCorner<3, 3>() /= std::max(spread, 1e-12);
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& row : rows) normal += row.transpose() * row;
  const Eigen::Matrix<double, 6, 6> scaled = scale * normal * scale;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(scaled);
  const double ratio = eigen.eigenvalues()(0) / eigen.eigenvalues()(5);
  if (!(ratio > options.min_condition)) {
    const Eigen::Matrix<double, 6, 1> weak = eigen.eigenvectors().col(0);
    std::ostringstream what;
    what << "the markers do not fix the pose: the objective is flat along (rotation "
         << weak.head<3>().transpose() << ", translation " << weak.tail<3>().transpose()
         << ") (eigenvalue ratio " << ratio << ")";
    result->undetermined_reason = what.str();
    return;
  }
  result->determined = true;
  const double variance = sum_squares / std::max(1, m - 6);
  const Eigen::Matrix<double, 6, 6> covariance = variance * normal.inverse();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> rot(covariance.topLeftCorner<3, 3>());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> trans(covariance.bottomRightCorner<3, 3>());
  result->rotation_sigma = std::sqrt(std::max(0.0, rot.eigenvalues()(2)));
  result->translation_sigma = std::sqrt(std::max(0.0, trans.eigenvalues()(2)));
}

}  // namespace hoikit
