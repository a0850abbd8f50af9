#include "hoikit/ranging/detector_bias.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/ranging/palm_pnp_ranging.h"

namespace hoikit {
namespace {

// Centroid and mean radius (pixels) of the usable palm keypoints; false with fewer
// than three.
bool PalmCentroid(const PalmObservation& obs, Eigen::Vector2d* centre, double* radius) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  int n = 0;
  for (int i : kPalmKeypoints) {
    if (!obs.usable[i]) continue;
    c += obs.pixel[i];
    ++n;
  }
  if (n < 3) return false;
  c /= n;
  double r = 0.0;
  for (int i : kPalmKeypoints) {
    if (obs.usable[i]) r += (obs.pixel[i] - c).norm();
  }
  *centre = c;
  *radius = r / n;
  return true;
}

// Step (pixels) of the numerical derivative of ln D_est by the contraction.
constexpr double kStepPx = 0.5;

struct Sample {
  double x = 0.0;  // -d ln D_est / d contraction, 1/pixels (≈ 1 / palm radius)
  double y = 0.0;  // ln(estimated / true distance)
  int group = 0;
};

struct Slope {
  double beta = 0.0;
  double std_error = 0.0;
  bool ok = false;
};

// Least-squares slope of y on x with one intercept per group; `keep` selects samples.
Slope FixedEffectsSlope(const std::vector<Sample>& s, const std::vector<bool>& keep,
                        int groups, std::vector<double>* residuals) {
  std::vector<double> sx(groups, 0.0), sy(groups, 0.0);
  std::vector<int> n(groups, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!keep[i]) continue;
    sx[s[i].group] += s[i].x;
    sy[s[i].group] += s[i].y;
    ++n[s[i].group];
  }
  double sxx = 0.0, sxy = 0.0;
  int used = 0, used_groups = 0;
  for (int g = 0; g < groups; ++g) used_groups += n[g] > 0 ? 1 : 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!keep[i]) continue;
    const int g = s[i].group;
    const double dx = s[i].x - sx[g] / n[g];
    sxx += dx * dx;
    sxy += dx * (s[i].y - sy[g] / n[g]);
    ++used;
  }
  Slope out;
  // The spread of 1/r within the hands must be real: 1e-12 1/px² is far below any
  // two distinct distances.
  if (!(sxx > 1e-12) || used <= used_groups + 1) return out;
  out.beta = sxy / sxx;
  double rss = 0.0;
  residuals->assign(s.size(), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const int g = s[i].group;
    if (n[g] == 0) continue;
    const double fit = sy[g] / n[g] + out.beta * (s[i].x - sx[g] / n[g]);
    (*residuals)[i] = s[i].y - fit;
    if (keep[i]) rss += (*residuals)[i] * (*residuals)[i];
  }
  out.std_error = std::sqrt(rss / (used - used_groups - 1) / sxx);
  out.ok = true;
  return out;
}

// The mean palm (keypoints 0, 5, 9, 13, 17, centroid at the origin) of a hand's world
// landmarks, each frame rotated onto the running mean (Kabsch, twice); nullopt without
// frames. World landmarks are noisy per frame but unbiased in shape; their scale does
// not matter here (it is the hand's constant c_g).
std::optional<std::array<Eigen::Vector3d, 5>> MeanWorldPalm(
    const std::vector<const std::array<Eigen::Vector3d, kNumHandKeypoints>*>& worlds) {
  if (worlds.empty()) return std::nullopt;
  const auto centred = [](const std::array<Eigen::Vector3d, kNumHandKeypoints>& w) {
    Eigen::Matrix<double, 3, 5> m;
    for (int j = 0; j < 5; ++j) m.col(j) = w[kPalmKeypoints[j]];
    m.colwise() -= m.rowwise().mean();
    return m;
  };
  Eigen::Matrix<double, 3, 5> mean = centred(*worlds.front());
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Matrix<double, 3, 5> sum = Eigen::Matrix<double, 3, 5>::Zero();
    for (const auto* w : worlds) {
      const Eigen::Matrix<double, 3, 5> q = centred(*w);
      const Eigen::Matrix3d h = q * mean.transpose();
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(
          h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
      sum += svd.matrixV() * d * svd.matrixU().transpose() * q;  // rotated onto mean
    }
    mean = sum / static_cast<double>(worlds.size());
  }
  std::array<Eigen::Vector3d, 5> layout;
  for (int j = 0; j < 5; ++j) layout[j] = mean.col(j);
  return layout;
}

}  // namespace

void DetectorBiasOptions::Check() const {
  HOIKIT_CHECK_OPTION(DetectorBiasOptions, max_iterations, max_iterations >= 1);
  HOIKIT_CHECK_OPTION(DetectorBiasOptions, tolerance_px, tolerance_px > 0);
  HOIKIT_CHECK_OPTION(DetectorBiasOptions, outlier_sigmas, outlier_sigmas > 1);
  HOIKIT_CHECK_OPTION(DetectorBiasOptions, min_frames, min_frames >= 3);
  HOIKIT_CHECK_OPTION(DetectorBiasOptions, max_contraction_px, max_contraction_px > 0);
  pose.Check();
}

void RemoveDetectorBias(double contraction_px, PalmObservation* obs,
                        const Eigen::Vector2d* centre_px) {
  if (contraction_px == 0.0) return;
  Eigen::Vector2d c;
  double radius;
  if (!PalmCentroid(*obs, &c, &radius)) return;
  if (centre_px != nullptr) c = *centre_px;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    if (!obs->usable[i]) continue;
    const Eigen::Vector2d offset = obs->pixel[i] - c;
    const double r = offset.norm();
    if (!(r > 1e-9)) continue;
    const double scale = std::max(0.0, 1.0 + contraction_px / r);
    obs->pixel[i] = c + scale * offset;
    obs->normalised[i] = {
        (obs->pixel[i].x() - obs->principal_point.x()) / obs->focal_xy.x(),
        (obs->pixel[i].y() - obs->principal_point.y()) / obs->focal_xy.y()};
  }
}

DetectorBias EstimateDetectorBias(const std::vector<PalmObservation>& frames,
                                  const std::vector<double>& distances,
                                  const std::vector<int>& groups,
                                  const DetectorBiasOptions& options) {
  options.Check();
  if (frames.size() != distances.size() ||
      (!groups.empty() && groups.size() != frames.size())) {
    ThrowBadInput("detector bias: " + std::to_string(frames.size()) + " frames, " +
                  std::to_string(distances.size()) + " distances and " +
                  std::to_string(groups.size()) + " hand labels");
  }
  // Dense group indices.
  std::map<int, int> index;
  std::vector<std::size_t> used;
  std::vector<int> group_of;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!(distances[i] > 0) || !std::isfinite(distances[i])) continue;
    if (frames[i].NumUsablePalmKeypoints() < 5) continue;
    const int label = groups.empty() ? 0 : groups[i];
    const auto it = index.emplace(label, static_cast<int>(index.size())).first;
    used.push_back(i);
    group_of.push_back(it->second);
  }
  if (static_cast<int>(used.size()) < options.min_frames) {
    ThrowBadInput("detector bias: " + std::to_string(used.size()) +
                      " frames with a palm and a distance; at least " +
                      std::to_string(options.min_frames) + " are needed",
                  {}, "record the hand at several known distances");
  }
  DetectorBias bias;
  bias.hands = static_cast<int>(index.size());
  // Each hand's palm layout: its own shape when the detections carry world landmarks.
  std::vector<std::vector<const std::array<Eigen::Vector3d, kNumHandKeypoints>*>> worlds(
      bias.hands);
  for (std::size_t k = 0; k < used.size(); ++k) {
    const PalmObservation& obs = frames[used[k]];
    if (obs.world) worlds[group_of[k]].push_back(&*obs.world);
  }
  std::vector<std::optional<std::array<Eigen::Vector3d, 5>>> layouts(bias.hands);
  for (int g = 0; g < bias.hands; ++g) layouts[g] = MeanWorldPalm(worlds[g]);
  const bool pooled = groups.empty();
  std::vector<bool> keep(used.size(), true);
  std::vector<double> residuals;
  double b = 0.0;
  Slope slope;
  for (int iter = 0; iter < options.max_iterations; ++iter) {
    std::vector<Sample> samples(used.size());
    for (std::size_t k = 0; k < used.size(); ++k) {
      if (!keep[k]) continue;
      PalmObservation obs = frames[used[k]];
      PalmObservation wider = obs;
      RemoveDetectorBias(b, &obs);
      const auto& own = layouts[group_of[k]];
      const auto& layout = own ? *own : AveragePalmLayout(obs.side);
      const PalmPose pose = SolvePalmPose(obs, layout, options.pose);
      Eigen::Vector2d c;
      double radius = 0.0;
      if (pose.status != RangeStatus::kOk || !PalmCentroid(obs, &c, &radius) ||
          !(radius > 0)) {
        keep[k] = false;
        continue;
      }
      const double y = std::log(pose.distance / distances[used[k]]);
      double x = 1.0 / radius;
      if (options.measured_response) {
        // How much this frame's distance responds to the contraction: ≈ 1 / r for a
        // palm facing the camera, less when it is tilted (the solver explains the
        // foreshortened axis by the tilt and takes the scale from the other one).
        RemoveDetectorBias(b + kStepPx, &wider);
        const PalmPose pose_wider = SolvePalmPose(wider, layout, options.pose);
        if (pose_wider.status != RangeStatus::kOk) {
          keep[k] = false;
          continue;
        }
        x = std::log(pose.distance / pose_wider.distance) / kStepPx;
      }
      // All frames pooled: the response of a hand of the layout's size at the true
      // distance (x · D / D_est), since a larger hand responds less at the same
      // distance, which would correlate size with x across hands.
      samples[k] = {pooled ? x * std::exp(-y) : x, y, group_of[k]};
    }
    slope = FixedEffectsSlope(samples, keep, bias.hands, &residuals);
    if (!slope.ok) {
      ThrowBadInput("detector bias: the known distances do not vary within a hand", {},
                    "record each hand at several distances across the working range");
    }
    if (iter == 0) {
      // Robust scale of the first fit's residuals; reject gross misfits once.
      std::vector<double> a;
      for (std::size_t k = 0; k < used.size(); ++k) {
        if (keep[k]) a.push_back(std::abs(residuals[k]));
      }
      const double limit = options.outlier_sigmas * 1.4826 * UpperMedian(std::move(a));
      for (std::size_t k = 0; k < used.size(); ++k) {
        if (keep[k] && std::abs(residuals[k]) > limit) {
          keep[k] = false;
          ++bias.rejected;
        }
      }
      slope = FixedEffectsSlope(samples, keep, bias.hands, &residuals);
      if (!slope.ok) {
        ThrowBadInput("detector bias: too few consistent frames", {},
                      "record each hand at several distances across the working range");
      }
    }
    b += slope.beta;
    if (std::abs(b) > options.max_contraction_px) {
      ThrowBadInput("detector bias: the frames imply a contraction of " +
                        std::to_string(b) + " px, beyond " +
                        std::to_string(options.max_contraction_px) + " px",
                    {}, "check that the distances belong to the frames (metres)");
    }
    if (std::abs(slope.beta) < options.tolerance_px) break;
  }
  bias.contraction_px = b;
  bias.std_error_px = slope.std_error;
  bias.frames = static_cast<int>(std::count(keep.begin(), keep.end(), true));
  return bias;
}

}  // namespace hoikit
