#include "hoikit/ranging/palm_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "hoikit/core/check.h"

namespace hoikit {
namespace {

struct Problem {
  int n = 0;
  std::array<Eigen::Vector3d, 5> x;  // layout points used
  std::array<Eigen::Vector2d, 5> m;  // normalised observations
  std::array<double, 5> weight{};    // detector confidence weight
  std::array<int, 5> index{};        // 0..4 into the layout
  Eigen::Vector2d f;                 // fx, fy
  double scale = 3.0;                // Cauchy scale, px
  // Rotation measured by the world landmarks (RotationFromWorld), with its information
  // in the cost's units (px² per rad², anisotropic: the palm's spread about each axis).
  bool has_prior = false;
  Eigen::Matrix3d r_prior = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d prior_info = Eigen::Matrix3d::Zero();
};

Eigen::Vector3d RotationError(const Eigen::Matrix3d& r, const Eigen::Matrix3d& prior) {
  const Eigen::AngleAxisd aa(r * prior.transpose());
  return aa.angle() * aa.axis();
}

struct Estimate {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double cost = INFINITY;
  bool ok = false;
};

// Robust cost (Cauchy, pixels²) at a pose; INFINITY if a point is behind the camera.
double Cost(const Problem& p, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  const double c2 = p.scale * p.scale;
  double cost = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const Eigen::Vector3d y = r * p.x[i] + t;
    if (y.z() < 1e-4) return INFINITY;
    const Eigen::Vector2d e = (y.head<2>() / y.z() - p.m[i]).cwiseProduct(p.f);
    cost += p.weight[i] * c2 * std::log1p(e.squaredNorm() / c2);
  }
  if (p.has_prior) {
    const Eigen::Vector3d e = RotationError(r, p.r_prior);
    cost += e.dot(p.prior_info * e);
  }
  return cost;
}

// IRLS Gauss-Newton with step halving.
Estimate Refine(const Problem& p, Estimate e, int max_iterations) {
  const double c2 = p.scale * p.scale;
  e.cost = Cost(p, e.r, e.t);
  if (!std::isfinite(e.cost)) return e;
  for (int iter = 0; iter < max_iterations; ++iter) {
    Eigen::Matrix<double, 6, 6> h = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < p.n; ++i) {
      const Eigen::Vector3d rx = e.r * p.x[i];
      const Eigen::Vector3d y = rx + e.t;
      const double iz = 1.0 / y.z();
      const Eigen::Vector2d u = y.head<2>() * iz;
      const Eigen::Vector2d res = (u - p.m[i]).cwiseProduct(p.f);
      const double w = p.weight[i] / (1.0 + res.squaredNorm() / c2);
      Eigen::Matrix<double, 2, 3> jp;
      jp << p.f.x() * iz, 0, -p.f.x() * u.x() * iz, 0, p.f.y() * iz,
          -p.f.y() * u.y() * iz;
      Eigen::Matrix<double, 2, 6> j;
      // d y / d omega = -[r x]_x for the left perturbation exp(omega) r.
      Eigen::Matrix3d skew;
      skew << 0, -rx.z(), rx.y(), rx.z(), 0, -rx.x(), -rx.y(), rx.x(), 0;
      j.leftCols<3>() = -jp * skew;
      j.rightCols<3>() = jp;
      h.noalias() += w * j.transpose() * j;
      g.noalias() += w * j.transpose() * res;
    }
    if (p.has_prior) {
      // d log(exp(w) R Rp^T) / d w ≈ I near the prior.
      h.topLeftCorner<3, 3>() += p.prior_info;
      g.head<3>() += p.prior_info * RotationError(e.r, p.r_prior);
    }
    h.diagonal().array() += 1e-9 * h.diagonal().maxCoeff() + 1e-12;
    const Eigen::Matrix<double, 6, 1> step = -h.ldlt().solve(g);
    if (!step.allFinite()) break;
    double lambda = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 4; ++halving, lambda *= 0.5) {
      const Eigen::Vector3d w = lambda * step.head<3>();
      const double angle = w.norm();
      const Eigen::Matrix3d dr =
          angle > 1e-15 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                        : Eigen::Matrix3d::Identity();
      const Eigen::Matrix3d r = dr * e.r;
      const Eigen::Vector3d t = e.t + lambda * step.tail<3>();
      const double cost = Cost(p, r, t);
      if (cost <= e.cost) {
        e.r = r;
        e.t = t;
        improved = e.cost - cost > 1e-12 * (1.0 + e.cost);
        e.cost = cost;
        break;
      }
    }
    // Converged when the step moves the palm by less than 1e-7 of its distance (0.1 µm
    // at 1 m) and turns it by less than 1e-7 rad.
    if (!improved ||
        (step.tail<3>().norm() < 1e-8 * e.t.norm() && step.head<3>().norm() < 1e-8)) {
      break;
    }
  }
  e.ok = std::isfinite(e.cost);
  return e;
}

// Weak-perspective start: m_i ≈ m0 + A · x_i,xy; returns the two planar candidates.
int WeakPerspectiveStarts(const Problem& p, std::array<Estimate, 2>* out, double* det_a) {
  Eigen::Matrix<double, 5, 3> m;
  Eigen::Matrix<double, 5, 2> b;
  for (int i = 0; i < p.n; ++i) {
    m.row(i) << p.x[i].x(), p.x[i].y(), 1.0;
    b.row(i) = p.m[i].transpose();
  }
  const auto mt = m.topRows(p.n);
  const Eigen::Matrix3d normal = mt.transpose() * mt;
  if (std::abs(normal.determinant()) < 1e-18) return 0;
  const Eigen::Matrix<double, 3, 2> sol =
      normal.ldlt().solve(mt.transpose() * b.topRows(p.n));
  const Eigen::Matrix2d a = sol.topRows<2>().transpose();  // rows: image x, y
  const Eigen::Vector2d m0 = sol.row(2).transpose();
  *det_a = a.determinant();
  const double tr = a.squaredNorm();
  const double disc = std::sqrt(std::max(0.0, tr * tr - 4.0 * (*det_a) * (*det_a)));
  const double s = std::sqrt(0.5 * (tr + disc));  // largest singular value of A
  if (!(s > 1e-9)) return 0;
  const Eigen::Vector2d a1 = a.col(0) / s, a2 = a.col(1) / s;
  const double r1 = std::sqrt(std::max(0.0, 1.0 - a1.squaredNorm()));
  const double r2 = std::sqrt(std::max(0.0, 1.0 - a2.squaredNorm()));
  const double dot = a1.dot(a2);
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? 1.0 : -1.0;
    double z1, z2;
    if (r1 >= r2) {
      z1 = sign * r1;
      z2 = r1 > 1e-9 ? -dot / z1 : sign * r2;
    } else {
      z2 = sign * r2;
      z1 = -dot / z2;
    }
    Eigen::Vector3d c1(a1.x(), a1.y(), z1), c2(a2.x(), a2.y(), z2);
    c1.normalize();
    c2 = (c2 - c2.dot(c1) * c1).normalized();
    Estimate& e = (*out)[k];
    e.r.col(0) = c1;
    e.r.col(1) = c2;
    e.r.col(2) = c1.cross(c2);
    e.t = Eigen::Vector3d(m0.x(), m0.y(), 1.0) / s;
  }
  return 2;
}

// The palm's rotation measured by the world landmarks: the Kabsch alignment (with
// scale, since the detector reports an average hand) of their palm onto the layout,
// weighted by the keypoints' score weights, and the information it carries about the
// rotation (1/rad²) from the alignment's own residuals: σ per axis of a landmark =
// the weighted residual RMS over the 8 degrees of freedom left (15 coordinates -
// rotation, translation, scale), at least `floor_m`.
struct WorldRotation {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
};

std::optional<WorldRotation> RotationFromWorld(
    const PalmObservation& obs, const std::array<Eigen::Vector3d, 5>& layout,
    const std::array<double, 5>& weight, double floor_m) {
  if (!obs.world) return std::nullopt;
  double wsum = 0.0;
  Eigen::Vector3d wc = Eigen::Vector3d::Zero(), lc = Eigen::Vector3d::Zero();
  for (int j = 0; j < 5; ++j) {
    wsum += weight[j];
    wc += weight[j] * (*obs.world)[kPalmKeypoints[j]];
    lc += weight[j] * layout[j];
  }
  if (!(wsum > 0)) return std::nullopt;
  wc /= wsum;
  lc /= wsum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 5; ++j)
    cov +=
        weight[j] * ((*obs.world)[kPalmKeypoints[j]] - wc) * (layout[j] - lc).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  WorldRotation out;
  out.r = svd.matrixU() * d * svd.matrixV().transpose();
  double num = 0.0, den = 0.0;
  for (int j = 0; j < 5; ++j) {
    num +=
        weight[j] * ((*obs.world)[kPalmKeypoints[j]] - wc).dot(out.r * (layout[j] - lc));
    den += weight[j] * (layout[j] - lc).squaredNorm();
  }
  const double scale = den > 0 ? num / den : 0.0;
  if (!(scale > 0)) return std::nullopt;
  double sse = 0.0;
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d res =
        (*obs.world)[kPalmKeypoints[j]] - wc - scale * out.r * (layout[j] - lc);
    sse += weight[j] * res.squaredNorm();
  }
  // In the layout's metres.
  const double sigma = std::max(floor_m, std::sqrt(sse / wsum * 5.0 / 8.0) / scale);
  for (int j = 0; j < 5; ++j) {
    Eigen::Matrix3d skew;
    const Eigen::Vector3d x = out.r * (layout[j] - lc);
    skew << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
    out.info += weight[j] * skew.transpose() * skew / (sigma * sigma);
  }
  return out;
}

}  // namespace

void PalmPoseOptions::Check() const {
  HOIKIT_CHECK_OPTION(PalmPoseOptions, robust_scale_px, robust_scale_px > 0);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, robust_scale_rel, robust_scale_rel >= 0);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, outlier_factor, outlier_factor > 1);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, max_iterations, max_iterations >= 1);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, ambiguity_ratio, ambiguity_ratio >= 1);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, world_sigma_floor_m, world_sigma_floor_m > 0);
  HOIKIT_CHECK_OPTION(PalmPoseOptions, zero_weight_score,
                      zero_weight_score >= 0 && zero_weight_score < full_weight_score);
}

PalmPose SolvePalmPose(const PalmObservation& obs,
                       const std::array<Eigen::Vector3d, 5>& layout,
                       const PalmPoseOptions& options,
                       const Eigen::Vector3d* prior_normal) {
  PalmPose result;
  Problem p;
  p.f = obs.focal_xy;
  for (int j = 0; j < 5; ++j) {
    const int k = kPalmKeypoints[j];
    if (!obs.usable[k]) continue;
    p.x[p.n] = layout[j];
    p.m[p.n] = obs.normalised[k];
    // Confident keypoints (score >= full_weight_score) count fully; below it the
    // weight falls quadratically to zero at zero_weight_score, so guessed (occluded)
    // keypoints barely pull on the pose.
    const double u =
        std::clamp((obs.score[k] - options.zero_weight_score) /
                       (options.full_weight_score - options.zero_weight_score),
                   0.0, 1.0);
    p.weight[p.n] = u * u;
    if (p.weight[p.n] <= 0.0) continue;
    p.index[p.n] = j;
    ++p.n;
  }
  result.used = p.n;
  if (p.n < 3) {
    result.status = RangeStatus::kTooFewKeypoints;
    return result;
  }
  std::array<Estimate, 2> starts;
  double det_a = 0.0;
  if (WeakPerspectiveStarts(p, &starts, &det_a) == 0) return result;  // kNoSolution
  double radius = 0.0;
  for (const auto& x : layout) radius += x.head<2>().norm() / 5.0;
  p.scale = std::max(options.robust_scale_px,
                     options.robust_scale_rel * radius * obs.focal / starts[0].t.z());

  std::optional<Eigen::Vector3d> prior;
  std::array<double, 5> score_weight{};
  for (int i = 0; i < p.n; ++i) score_weight[p.index[i]] = p.weight[i];
  if (const auto rw = options.world_prior ? RotationFromWorld(obs, layout, score_weight,
                                                              options.world_sigma_floor_m)
                                          : std::nullopt) {
    prior = rw->r.col(2);
    p.has_prior = true;
    p.r_prior = rw->r;
    // In the cost's pixel units: times the keypoints' σ (≈ scale / 3) squared.
    p.prior_info = std::pow(p.scale / 3.0, 2) * rw->info;
  } else if (prior_normal != nullptr) {
    prior = *prior_normal;
  }
  Estimate best;
  // A gross outlier among 5 points can be absorbed by a wrong tilt, leaving no single
  // large residual. When the all-point fit is poor, also fit every leave-one-out subset
  // and keep the candidate with the lowest robust cost over all points; the outlier
  // test below then removes the culprit.
  if (options.leave_one_out && p.n >= 4) {
    std::array<Estimate, 2> refined;
    for (int k = 0; k < 2; ++k) refined[k] = Refine(p, starts[k], options.max_iterations);
    Estimate full = refined[0].cost <= refined[1].cost ? refined[0] : refined[1];
    double worst = 0.0;
    for (int i = 0; i < p.n && full.ok; ++i) {
      const Eigen::Vector3d y = full.r * p.x[i] + full.t;
      worst = std::max(worst, (y.head<2>() / y.z() - p.m[i]).cwiseProduct(p.f).norm());
    }
    if (full.ok && worst > 2.0 * p.scale) {
      for (int leave = 0; leave < p.n; ++leave) {
        Problem q = p;
        q.n = 0;
        for (int i = 0; i < p.n; ++i) {
          if (i == leave) continue;
          q.x[q.n] = p.x[i];
          q.m[q.n] = p.m[i];
          q.weight[q.n] = p.weight[i];
          q.index[q.n] = p.index[i];
          ++q.n;
        }
        std::array<Estimate, 2> sub;
        double det_q = 0.0;
        if (WeakPerspectiveStarts(q, &sub, &det_q) == 0) continue;
        for (int k = 0; k < 2; ++k) {
          const Estimate e = Refine(q, sub[k], options.max_iterations);
          if (!e.ok) continue;
          const double cost = Cost(p, e.r, e.t);
          if (cost < full.cost) {
            full = e;
            full.cost = cost;
            starts = {e, e};
          }
        }
      }
    }
  }
  for (int round = 0;; ++round) {
    std::array<Estimate, 2> refined;
    for (int k = 0; k < 2; ++k) refined[k] = Refine(p, starts[k], options.max_iterations);
    const int lo = refined[0].cost <= refined[1].cost ? 0 : 1;
    best = refined[lo];
    result.ambiguous =
        refined[1 - lo].cost < options.ambiguity_ratio * refined[lo].cost + 1e-9;
    if (result.ambiguous && refined[1 - lo].ok && prior) {
      const auto& other = refined[1 - lo];
      if (other.r.col(2).dot(*prior) > best.r.col(2).dot(*prior)) best = other;
    }
    if (!best.ok) return result;
    if (p.n <= 3 || round >= 2) break;
    // Drop the worst keypoint if it is an outlier, and solve again from the estimate.
    int worst = -1;
    double worst_e = options.outlier_factor * p.scale;
    for (int i = 0; i < p.n; ++i) {
      const Eigen::Vector3d y = best.r * p.x[i] + best.t;
      const double e = (y.head<2>() / y.z() - p.m[i]).cwiseProduct(p.f).norm();
      if (e > worst_e) {
        worst_e = e;
        worst = i;
      }
    }
    if (worst < 0) break;
    for (int i = worst; i + 1 < p.n; ++i) {
      p.x[i] = p.x[i + 1];
      p.m[i] = p.m[i + 1];
      p.weight[i] = p.weight[i + 1];
      p.index[i] = p.index[i + 1];
    }
    --p.n;
    // Start again from the reduced set: without the outlier the weak-perspective
    // start is reliable, and both planar candidates are kept.
    if (WeakPerspectiveStarts(p, &starts, &det_a) == 0) starts = {best, best};
  }
  result.used = p.n;
  for (int i = 0; i < p.n; ++i) result.weight[p.index[i]] = p.weight[i];
  result.cam_from_palm = Rigid3d(best.r, best.t);
  result.distance = best.t.norm();
  // Unweighted: a frame whose kept keypoints, trusted or not, cannot all be explained
  // by one rigid palm is refused. (Weighting the RMS by the scores ranges 0.3 % more
  // frames of the hands-mono benchmark, all of them occluded and poorly: its MRE under
  // occlusion rose from 2.44 % to 2.62 %.)
  double sse = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const Eigen::Vector3d y = best.r * p.x[i] + best.t;
    sse += (y.head<2>() / y.z() - p.m[i]).cwiseProduct(p.f).squaredNorm();
  }
  result.rms_px = std::sqrt(sse / p.n);
  // No rigid palm in front of the camera explains the keypoints (e.g. three left, one
  // of them grossly displaced): no distance rather than a wild one.
  if (!(best.t.z() > 0) || result.rms_px > options.outlier_factor * p.scale) {
    result.status = RangeStatus::kNoSolution;
    return result;
  }
  result.status = RangeStatus::kOk;
  return result;
}

}  // namespace hoikit
