#include "hoikit/ranging/information_bound.h"

#include <Eigen/Dense>
#include <cmath>
#include <map>

namespace hoikit {
namespace {

// The projected palm keypoints with information, their σ, and their centroid.
struct ProjectedPalm {
  std::vector<Eigen::Vector2d> px;
  std::vector<double> sigma;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

ProjectedPalm Project(const PalmBoundFrame& frame, const Camera& camera) {
  ProjectedPalm p;
  for (int j = 0; j < 5; ++j) {
    if (!(frame.noise_px[j] > 0)) continue;
    p.px.push_back(camera.ImgFromCam(frame.palm_in_cam[j]));
    p.sigma.push_back(frame.noise_px[j]);
    p.centroid += p.px.back();
  }
  if (!p.px.empty()) p.centroid /= static_cast<double>(p.px.size());
  return p;
}

}  // namespace

double ContractionResponse(const PalmBoundFrame& frame, const Camera& camera) {
  const ProjectedPalm p = Project(frame, camera);
  if (p.px.size() < 3) return 0.0;
  double sum_r = 0.0, sum_r2 = 0.0;
  for (const Eigen::Vector2d& u : p.px) {
    const double r = (u - p.centroid).norm();
    sum_r += r;
    sum_r2 += r * r;
  }
  return sum_r2 > 0 ? sum_r / sum_r2 : 0.0;
}

std::optional<double> CalibrationScaleCrb(const std::vector<PalmBoundFrame>& frames,
                                          const Camera& camera) {
  double information = 0.0;
  for (const PalmBoundFrame& frame : frames) {
    const ProjectedPalm p = Project(frame, camera);
    if (p.px.size() < 3) continue;
    // Parameters (ln s, t_x, t_y, θ); Jacobian of point i: [q_i, I₂, J q_i].
    Eigen::Matrix4d f = Eigen::Matrix4d::Zero();
    for (std::size_t i = 0; i < p.px.size(); ++i) {
      const Eigen::Vector2d q = p.px[i] - p.centroid;
      Eigen::Matrix<double, 2, 4> jac;
      jac.col(0) = q;
      jac.block<2, 2>(0, 1).setIdentity();
      jac.col(3) = Eigen::Vector2d(-q.y(), q.x());
      f.noalias() += jac.transpose() * jac / (p.sigma[i] * p.sigma[i]);
    }
    const Eigen::Matrix3d nuisance = f.bottomRightCorner<3, 3>();
    const Eigen::Vector3d cross = f.block<3, 1>(1, 0);
    information += f(0, 0) - cross.dot(nuisance.ldlt().solve(cross));
  }
  if (!(information > 0)) return std::nullopt;
  return 1.0 / std::sqrt(information);
}

std::optional<double> ContractionCrb(const std::vector<ContractionSample>& samples) {
  struct Sums {
    double w = 0.0, wx = 0.0, wx2 = 0.0;
  };
  std::map<int, Sums> groups;
  for (const ContractionSample& s : samples) {
    if (!(s.rel_std > 0) || !std::isfinite(s.response)) continue;
    Sums& g = groups[s.group];
    const double w = 1.0 / (s.rel_std * s.rel_std);
    g.w += w;
    g.wx += w * s.response;
    g.wx2 += w * s.response * s.response;
  }
  // Σ_i w_i (x_i - x̄_g)² = Σ w x² - (Σ w x)² / Σ w per group.
  double information = 0.0;
  for (const auto& [id, g] : groups) information += g.wx2 - g.wx * g.wx / g.w;
  if (!(information > 0)) return std::nullopt;
  return 1.0 / std::sqrt(information);
}

double InformationMatchedStd(double frame_std, double distance, double response,
                             const FrameInformation& info) {
  double rel2 = info.scale_rel_std * info.scale_rel_std;
  if (info.shared_contraction) {
    const double dx = response - info.calibration_response;
    rel2 += info.frame_contraction_std * info.frame_contraction_std * dx * dx;
  } else {
    const double c = info.calibration_contraction_std * info.calibration_response;
    const double e = info.frame_contraction_std * response;
    rel2 += c * c + e * e;
  }
  return std::sqrt(frame_std * frame_std + distance * distance * rel2);
}

}  // namespace hoikit
