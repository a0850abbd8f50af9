#include "hoikit/geometry/triangulation.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit {
namespace {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

// Relative thresholds of the linear solve, on the conditioned problem (camera centres
// centred and scaled to unit RMS distance, rows of the DLT system of unit norm):
// a homogeneous coordinate w below this means the point is further away than ~1e10
// baselines, i.e. the rays are parallel to within double rounding.
constexpr double kMinHomogeneousW = 1e-10;
// A second-smallest singular value below this fraction of the largest means the null
// space is 2-D (e.g. two views along one and the same ray).
constexpr double kNullSpaceTolerance = 1e-10;
// Camera centres whose RMS spread is below this (relative to their distance from the
// origin, plus 1 m) coincide.
constexpr double kMinBaseline = 1e-12;
// The inhomogeneous method's normal equations are singular when a pivot of their LDLT
// factorisation is below this fraction of their trace.
constexpr double kNormalEquationsTolerance = 1e-12;

}  // namespace

std::string_view ToString(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kSuccess:
      return "success";
    case TriangulationStatus::kTooFewViews:
      return "too few views";
    case TriangulationStatus::kInvalidInput:
      return "non-finite input";
    case TriangulationStatus::kDegenerate:
      return "degenerate geometry";
    case TriangulationStatus::kSmallRayAngle:
      return "ray angle too small";
    case TriangulationStatus::kBehindCamera:
      return "behind a camera";
  }
  return "unknown";
}

void TriangulationOptions::Check() const {
  HOIKIT_CHECK_OPTION(TriangulationOptions, min_depth, min_depth >= 0.0);
  HOIKIT_CHECK_OPTION(TriangulationOptions, min_ray_angle,
                      min_ray_angle >= 0.0 && min_ray_angle < std::numbers::pi);
  HOIKIT_CHECK_OPTION(TriangulationOptions, reweighting_iterations,
                      reweighting_iterations >= 0);
}

Eigen::Vector3d CameraCenterInWorld(const Matrix34d& cam_from_world) {
  return -cam_from_world.leftCols<3>().transpose() * cam_from_world.col(3);
}

double RayAngle(const Eigen::Vector3d& direction_a, const Eigen::Vector3d& direction_b) {
  return std::atan2(direction_a.cross(direction_b).norm(), direction_a.dot(direction_b));
}

double TriangulationAngle(const Eigen::Vector3d& center_a_in_world,
                          const Eigen::Vector3d& center_b_in_world,
                          const Eigen::Vector3d& point_in_world) {
  return RayAngle(center_a_in_world - point_in_world, center_b_in_world - point_in_world);
}

namespace {

// H&Z §12.2's homogeneous method on the conditioned problem, reweighted by depth.
// kDegenerate when the centres coincide, the null space is 2-D or the point is at
// infinity.
TriangulationStatus SolveConditionedDlt(std::span<const Matrix34d> cams_from_world,
                                        std::span<const Eigen::Vector2d> points_normalised,
                                        std::span<const Eigen::Vector3d> centers,
                                        const TriangulationOptions& options,
                                        Eigen::Vector3d* point_in_world) {
  const size_t n = cams_from_world.size();
  // Conditioning (H&Z §4.4): x_in_world = centroid + spread * x', so that the camera
  // centres have zero mean and unit RMS distance in the conditioned frame.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    centroid += centers[i];
  }
  centroid /= static_cast<double>(n);
  double spread2 = 0.0;
  for (const Eigen::Vector3d& c : centers) {
    spread2 += (c - centroid).squaredNorm();
  }
  const double spread = std::sqrt(spread2 / static_cast<double>(n));
  if (!(spread > kMinBaseline * (1.0 + centroid.norm()))) {
    return TriangulationStatus::kDegenerate;
  }

  // H&Z Eq. 12.1, per view: u p3^T - p1^T and v p3^T - p2^T, with P' = P [s I, c; 0 1]
  // in the conditioned frame. A row times (x', 1) is depth * (reprojection error).
  std::vector<Matrix34d> conditioned(n);
  Eigen::MatrixXd rows(2 * n, 4);
  for (size_t i = 0; i < n; ++i) {
    Matrix34d& p = conditioned[i];
    p.leftCols<3>() = cams_from_world[i].leftCols<3>() * spread;
    p.col(3) = cams_from_world[i].leftCols<3>() * centroid + cams_from_world[i].col(3);
    const Eigen::Vector2d& x = points_normalised[i];
    rows.row(2 * i) = x.x() * p.row(2) - p.row(0);
    rows.row(2 * i + 1) = x.y() * p.row(2) - p.row(1);
  }
  // First solve with rows of unit norm (the depths are not known yet).
  Eigen::MatrixXd a = rows;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    const double norm = a.row(r).norm();
    if (norm > 0.0) {
      a.row(r) /= norm;
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (!(sv(2) > kNullSpaceTolerance * sv(0))) {
    return TriangulationStatus::kDegenerate;
  }
  Eigen::Vector4d h = svd.matrixV().col(3);
  if (!(std::abs(h(3)) > kMinHomogeneousW * h.head<3>().norm())) {
    return TriangulationStatus::kDegenerate;  // point at infinity
  }
  h /= h(3);
  // Iterative-linear refinement (Hartley & Sturm 1997, §5.2): dividing each view's rows
  // by its depth at the current estimate turns the algebraic error into the
  // reprojection error, so the solution approaches the maximum-likelihood point.
  for (int iteration = 0; iteration < options.reweighting_iterations; ++iteration) {
    bool in_front = true;
    for (size_t i = 0; i < n && in_front; ++i) {
      const double depth = conditioned[i].row(2).dot(h);
      in_front = depth > 0.0;
      a.middleRows(2 * i, 2) = rows.middleRows(2 * i, 2) / depth;
    }
    if (!in_front) {
      break;  // the cheirality check reports it
    }
    svd.compute(a, Eigen::ComputeFullV);
    const Eigen::Vector4d refined = svd.matrixV().col(3);
    if (!(std::abs(refined(3)) > kMinHomogeneousW * refined.head<3>().norm())) {
      break;
    }
    h = refined / refined(3);
  }
  *point_in_world = centroid + spread * h.head<3>();
  return TriangulationStatus::kSuccess;
}

// H&Z §12.2's inhomogeneous method: per view (x p3 - p1) X = 0 and (y p3 - p2) X = 0
// for X = [x; 1]; with the rows [a | b], each divided by |a|, this is a x = -b, solved
// through the 3x3 normal equations. kDegenerate when they are singular.
TriangulationStatus SolveNormalEquations(std::span<const Matrix34d> cams_from_world,
                                         std::span<const Eigen::Vector2d> points_normalised,
                                         Eigen::Vector3d* point_in_world) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < cams_from_world.size(); ++i) {
    const Matrix34d& p = cams_from_world[i];
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Matrix<double, 1, 4> row =
          points_normalised[i][axis] * p.row(2) - p.row(axis);
      const Eigen::Vector3d a = row.head<3>().transpose();
      const double norm2 = a.squaredNorm();
      if (!(norm2 > 0.0)) return TriangulationStatus::kDegenerate;
      ata.noalias() += a * a.transpose() / norm2;
      atb.noalias() -= a * (row(3) / norm2);
    }
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success ||
      !(ldlt.vectorD().minCoeff() > kNormalEquationsTolerance * ata.trace())) {
    return TriangulationStatus::kDegenerate;
  }
  *point_in_world = ldlt.solve(atb);
  return TriangulationStatus::kSuccess;
}

}  // namespace

namespace {

// The checks both entry points share: sizes (a programmer's mistake, thrown), the
// number of views and finite input (statuses).
TriangulationStatus CheckInput(std::span<const Matrix34d> cams_from_world,
                               std::span<const Eigen::Vector2d> points_normalised,
                               const TriangulationOptions& options) {
  options.Check();
  if (cams_from_world.size() != points_normalised.size()) {
    throw Error(ErrorKind::kInternal,
                "TriangulatePoint: " + std::to_string(cams_from_world.size()) +
                    " cameras but " + std::to_string(points_normalised.size()) +
                    " observations");
  }
  if (cams_from_world.size() < 2) {
    return TriangulationStatus::kTooFewViews;
  }
  for (size_t i = 0; i < cams_from_world.size(); ++i) {
    if (!cams_from_world[i].allFinite() || !points_normalised[i].allFinite()) {
      return TriangulationStatus::kInvalidInput;
    }
  }
  return TriangulationStatus::kSuccess;
}

// The chosen method's point; kDegenerate unless it is finite. `centres` (the camera
// centres) are needed by kConditionedDlt only.
TriangulationStatus Solve(std::span<const Matrix34d> cams_from_world,
                          std::span<const Eigen::Vector2d> points_normalised,
                          std::span<const Eigen::Vector3d> centers,
                          const TriangulationOptions& options,
                          Eigen::Vector3d* point_in_world) {
  const TriangulationStatus solved =
      options.method == LinearTriangulationMethod::kConditionedDlt
          ? SolveConditionedDlt(cams_from_world, points_normalised, centers, options,
                                point_in_world)
          : SolveNormalEquations(cams_from_world, points_normalised, point_in_world);
  return solved == TriangulationStatus::kSuccess && point_in_world->allFinite()
             ? TriangulationStatus::kSuccess
             : TriangulationStatus::kDegenerate;
}

// Depth (z in the camera frame, metres) of the point in view i, as the dot product of
// the third row, so both methods test it alike.
double Depth(const Matrix34d& cam_from_world, const Eigen::Vector3d& point_in_world) {
  return cam_from_world.block<1, 3>(2, 0).dot(point_in_world) + cam_from_world(2, 3);
}

std::vector<Eigen::Vector3d> Centers(std::span<const Matrix34d> cams_from_world) {
  std::vector<Eigen::Vector3d> centers(cams_from_world.size());
  for (size_t i = 0; i < cams_from_world.size(); ++i) {
    centers[i] = CameraCenterInWorld(cams_from_world[i]);
  }
  return centers;
}

}  // namespace

TriangulationStatus TriangulateLinearPoint(
    std::span<const Matrix34d> cams_from_world,
    std::span<const Eigen::Vector2d> points_normalised, const TriangulationOptions& options,
    Eigen::Vector3d* point_in_world) {
  const TriangulationStatus input = CheckInput(cams_from_world, points_normalised, options);
  if (input != TriangulationStatus::kSuccess) return input;
  const std::vector<Eigen::Vector3d> centers =
      options.method == LinearTriangulationMethod::kConditionedDlt
          ? Centers(cams_from_world)
          : std::vector<Eigen::Vector3d>{};
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  const TriangulationStatus solved =
      Solve(cams_from_world, points_normalised, centers, options, &point);
  if (solved != TriangulationStatus::kSuccess) return solved;
  for (const Matrix34d& cam_from_world : cams_from_world) {
    if (!(Depth(cam_from_world, point) > options.min_depth)) {
      return TriangulationStatus::kBehindCamera;
    }
  }
  *point_in_world = point;
  return TriangulationStatus::kSuccess;
}

TriangulationResult TriangulatePoint(std::span<const Matrix34d> cams_from_world,
                                     std::span<const Eigen::Vector2d> points_normalised,
                                     const TriangulationOptions& options) {
  TriangulationResult result;
  result.status = CheckInput(cams_from_world, points_normalised, options);
  if (!result.ok()) return result;
  const size_t n = cams_from_world.size();
  const std::vector<Eigen::Vector3d> centers = Centers(cams_from_world);
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  result.status = Solve(cams_from_world, points_normalised, centers, options, &point);
  if (!result.ok()) return result;

  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      result.max_ray_angle = std::max(result.max_ray_angle,
                                      TriangulationAngle(centers[i], centers[j], point));
    }
  }
  double sum2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (!(Depth(cams_from_world[i], point) > options.min_depth)) {
      result.status = TriangulationStatus::kBehindCamera;
      return result;
    }
    const Eigen::Vector3d x_in_cam =
        cams_from_world[i].leftCols<3>() * point + cams_from_world[i].col(3);
    sum2 += (x_in_cam.head<2>() / x_in_cam.z() - points_normalised[i]).squaredNorm();
  }
  if (result.max_ray_angle < options.min_ray_angle) {
    result.status = TriangulationStatus::kSmallRayAngle;
    return result;
  }
  result.point_in_world = point;
  result.rms_reprojection_error = std::sqrt(sum2 / static_cast<double>(n));
  return result;
}

TriangulationResult TriangulatePoint(std::span<const Rigid3d> cams_from_world,
                                     std::span<const Eigen::Vector2d> points_normalised,
                                     const TriangulationOptions& options) {
  std::vector<Matrix34d> matrices;
  matrices.reserve(cams_from_world.size());
  for (const Rigid3d& cam_from_world : cams_from_world) {
    matrices.push_back(cam_from_world.ToMatrix4().topRows<3>());
  }
  return TriangulatePoint(matrices, points_normalised, options);
}

}  // namespace hoikit
