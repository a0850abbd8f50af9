#include "hoikit/detect/marker_edge_refinement.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"
#include "hoikit/core/median.h"
#include "hoikit/detect/marker_fit_space.h"

namespace hoikit {
namespace {

constexpr double kProfileStepPx = 0.25;  // spacing of the samples across an edge

// Bilinear grey level at a subpixel position (OpenCV pixel centres) whose four
// neighbours are in the image.
inline double SampleInside(const cv::Mat& gray, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double ax = x - x0, ay = y - y0;
  const uchar* r0 = gray.ptr<uchar>(y0) + x0;
  const uchar* r1 = gray.ptr<uchar>(y0 + 1) + x0;
  return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) +
         ay * ((1 - ax) * r1[0] + ax * r1[1]);
}

// Whether SampleInside may sample at (x, y).
bool Inside(const cv::Mat& gray, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  return x0 >= 0 && y0 >= 0 && x0 + 1 < gray.cols && y0 + 1 < gray.rows;
}

// Offset along `normal` (pixels, outward) of the strongest dark-to-light step within
// +-range of `p`; nullopt when none is steep enough or the peak is at the range's end.
// The derivative peak finds the step; its position is then the area balance of the
// profile over a window centred on it, x = a + integral_a^b (I(b) - I(s)) / (I(b) -
// I(a)) ds, exact for any symmetric blur whatever the edge's subpixel phase (a peak
// fitted to interpolated samples is pulled by up to ~0.15 px towards pixel centres).
std::optional<double> EdgeOffset(const cv::Mat& gray, const Eigen::Vector2d& p,
                                 const Eigen::Vector2d& normal, double range,
                                 double min_gradient) {
  constexpr double kWindowPx = 1.5;  // half-width of the area window, ~2 blur sigmas
  const int per_px = static_cast<int>(std::lround(1.0 / kProfileStepPx));
  const int half =
      static_cast<int>(std::ceil((range + kWindowPx + 1.0) / kProfileStepPx));
  // The profile is a segment: inside the image when both its ends are.
  const Eigen::Vector2d first = p - (half * kProfileStepPx) * normal;
  const Eigen::Vector2d last = p + (half * kProfileStepPx) * normal;
  if (!Inside(gray, first.x(), first.y()) || !Inside(gray, last.x(), last.y())) {
    return std::nullopt;
  }
  thread_local std::vector<double> intensity;  // reused: one call per edge sample
  intensity.resize(2 * half + 1);
  for (int j = -half; j <= half; ++j) {
    const Eigen::Vector2d q = p + (j * kProfileStepPx) * normal;
    intensity[j + half] = SampleInside(gray, q.x(), q.y());
  }
  const auto at = [&](double s) {  // linear in the samples, s in pixels
    const double u = std::clamp(s / kProfileStepPx + half, 0.0, 2.0 * half);
    const int i = std::min(static_cast<int>(u), 2 * half - 1);
    return intensity[i] + (u - i) * (intensity[i + 1] - intensity[i]);
  };
  // Derivative over a 1 px baseline (grey levels per pixel).
  const auto derivative = [&](int j) {
    return (intensity[j + half + per_px / 2] - intensity[j + half - per_px / 2]);
  };
  int best = 0;
  double best_value = -1.0;
  const int limit = static_cast<int>(std::floor(range / kProfileStepPx));
  for (int j = -limit; j <= limit; ++j) {
    const double d = derivative(j);
    if (d > best_value) {
      best_value = d;
      best = j;
    }
  }
  if (best_value < min_gradient || best <= -limit || best >= limit) return std::nullopt;
  if (derivative(best - 1) > best_value || derivative(best + 1) > best_value) {
    return std::nullopt;  // not a local maximum
  }
  double x = best * kProfileStepPx;
  for (int round = 0; round < 2; ++round) {
    const double a = x - kWindowPx, b = x + kWindowPx;
    const double ia = at(a), ib = at(b);
    if (!(ib - ia > min_gradient)) return std::nullopt;
    double area = 0.0;  // trapezoid rule on the sample grid
    const int n = static_cast<int>(std::lround(2 * kWindowPx / kProfileStepPx));
    for (int i = 0; i < n; ++i) {
      const double s0 = a + i * kProfileStepPx, s1 = s0 + kProfileStepPx;
      area += 0.5 * kProfileStepPx * ((ib - at(s0)) + (ib - at(s1)));
    }
    const double next = a + area / (ib - ia);
    if (!(std::abs(next - best * kProfileStepPx) <= 1.0)) return std::nullopt;
    x = next;
  }
  return x;
}

// One side's edge in fit space, in a local frame (origin, unit direction u, normal
// n): r(s) = a + b s + c s^2 with s = u.(x - origin), r = n.(x - origin). A straight
// line (c = 0) in undistorted coordinates; without a camera the quadratic term takes
// the lens's bending of the side when the points show it (F-test below).
struct SideCurve {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d u = Eigen::Vector2d::UnitX(), n = Eigen::Vector2d::UnitY();
  Eigen::Vector3d coeff = Eigen::Vector3d::Zero();  // a, b, c
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();    // of coeff (fit-space units)
  int points = 0;

  double S(const Eigen::Vector2d& x) const { return u.dot(x - origin); }
  double R(double s) const { return coeff(0) + s * (coeff(1) + s * coeff(2)); }
  Eigen::Vector2d At(double s) const { return origin + s * u + R(s) * n; }
  // Signed distance-like residual of x (zero on the curve) and its gradient.
  double F(const Eigen::Vector2d& x) const { return n.dot(x - origin) - R(S(x)); }
  Eigen::Vector2d Gradient(const Eigen::Vector2d& x) const {
    return n - (coeff(1) + 2.0 * coeff(2) * S(x)) * u;
  }
  double OffsetVariance(double s) const {
    const Eigen::Vector3d v(1.0, s, s * s);
    return v.dot(cov * v);
  }
};

// Least-squares fit of r(s) to `points` (fit space), trimming outliers by the median
// absolute deviation (never below `floor`). `allow_quadratic`: keep c when an F-test
// says the bending is real (F > 10 at ~1 sample per pixel), else c = 0.
std::optional<SideCurve> FitSide(const std::vector<Eigen::Vector2d>& points,
                                 const Eigen::Vector2d& origin, const Eigen::Vector2d& u,
                                 bool allow_quadratic, double floor, int min_points) {
  SideCurve curve;
  curve.origin = origin;
  curve.u = u;
  curve.n = Eigen::Vector2d(-u.y(), u.x());
  std::vector<Eigen::Vector2d> local;  // (s, r)
  for (const Eigen::Vector2d& x : points) {
    local.emplace_back(curve.u.dot(x - origin), curve.n.dot(x - origin));
  }
  std::vector<bool> keep(local.size(), true);
  int terms = 2;
  double rss = 0.0;
  int kept = 0;
  for (int round = 0; round < 4; ++round) {
    // Solve the line and (optionally) the quadratic on the kept points.
    const auto solve = [&](int k, Eigen::Vector3d* coeff, Eigen::Matrix3d* normal_inv,
                           double* sum_sq) {
      Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < local.size(); ++i) {
        if (!keep[i]) continue;
        const double s = local[i].x();
        const Eigen::Vector3d v(1.0, s, k == 3 ? s * s : 0.0);
        a += v * v.transpose();
        b += v * local[i].y();
      }
      if (k == 2) a(2, 2) = 1.0;  // c fixed at 0
      *normal_inv = a.inverse();
      *coeff = *normal_inv * b;
      if (k == 2) {
        (*coeff)(2) = 0.0;
        (*normal_inv)(2, 2) = 0.0;
      }
      *sum_sq = 0.0;
      for (std::size_t i = 0; i < local.size(); ++i) {
        if (!keep[i]) continue;
        const double s = local[i].x();
        *sum_sq += std::pow(
            local[i].y() - ((*coeff)(0) + s * ((*coeff)(1) + s * (*coeff)(2))), 2);
      }
    };
    kept = static_cast<int>(std::count(keep.begin(), keep.end(), true));
    if (kept < min_points) return std::nullopt;
    Eigen::Vector3d coeff2, coeff3;
    Eigen::Matrix3d inv2, inv3;
    double rss2 = 0.0, rss3 = 0.0;
    solve(2, &coeff2, &inv2, &rss2);
    terms = 2;
    curve.coeff = coeff2;
    curve.cov = inv2;
    rss = rss2;
    if (allow_quadratic && kept > min_points + 1) {
      solve(3, &coeff3, &inv3, &rss3);
      const double f = (rss2 - rss3) / std::max(rss3 / (kept - 3), 1e-30);
      if (f > 10.0) {
        terms = 3;
        curve.coeff = coeff3;
        curve.cov = inv3;
        rss = rss3;
      }
    }
    std::vector<double> abs_r(local.size());
    std::vector<double> kept_r;
    for (std::size_t i = 0; i < local.size(); ++i) {
      abs_r[i] = std::abs(local[i].y() - curve.R(local[i].x()));
      if (keep[i]) kept_r.push_back(abs_r[i]);
    }
    const double limit = std::max(3.0 * 1.4826 * UpperMedian(std::move(kept_r)), floor);
    bool changed = false;
    for (std::size_t i = 0; i < local.size(); ++i) {
      const bool k = abs_r[i] <= limit;
      changed = changed || k != keep[i];
      keep[i] = k;
    }
    if (!changed) break;
  }
  kept = static_cast<int>(std::count(keep.begin(), keep.end(), true));
  if (kept < min_points) return std::nullopt;
  curve.points = kept;
  curve.cov *= rss / std::max(1, kept - terms);
  return curve;
}

// Where two sides meet: Newton on (F_a, F_b) = 0 from the sides' chords' crossing.
std::optional<Eigen::Vector2d> Intersect(const SideCurve& a, const SideCurve& b) {
  Eigen::Vector2d x = b.origin;  // corner k is side b's start and side a's end
  for (int it = 0; it < 8; ++it) {
    Eigen::Matrix2d j;
    j << a.Gradient(x).transpose(), b.Gradient(x).transpose();
    const double det = j.determinant();
    if (std::abs(det) < 1e-3) return std::nullopt;  // nearly parallel sides
    const Eigen::Vector2d step = j.inverse() * Eigen::Vector2d(a.F(x), b.F(x));
    x -= step;
    if (step.norm() < 1e-12 * (1.0 + x.norm())) break;
  }
  if (!x.allFinite()) return std::nullopt;
  return x;
}

// Edge points of side k (corners k -> k+1), in fit space. `side_px(t)` gives the
// side's pixel position at t in [0, 1]; `inward_px` a point inside the marker.
template <typename SideFn>
std::vector<Eigen::Vector2d> EdgePoints(const cv::Mat& gray, const MarkerFitSpace& space,
                                        const SideFn& side_px, double length_px,
                                        const Eigen::Vector2d& inward_px, double range,
                                        const MarkerEdgeRefinementOptions& options) {
  std::vector<Eigen::Vector2d> points;
  if (length_px <= 0) return points;
  const double margin =
      std::max(options.corner_margin_px, options.corner_margin_fraction * length_px);
  const double t0 = margin / length_px, t1 = 1.0 - t0;
  if (t1 <= t0) return points;
  const int count = std::max(2, static_cast<int>((t1 - t0) * length_px));  // ~1 per px
  const double dt = 0.5 / length_px;
  // The last edge point in fit space, once there is one.
  bool has_previous = false;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (int i = 0; i <= count; ++i) {
    const double t = t0 + (t1 - t0) * i / count;
    const Eigen::Vector2d p = side_px(t);
    const Eigen::Vector2d tangent = side_px(t + dt) - side_px(t - dt);
    if (tangent.norm() < 1e-9) continue;
    Eigen::Vector2d normal(-tangent.y(), tangent.x());
    normal.normalize();
    if (normal.dot(p - inward_px) < 0) normal = -normal;  // outward
    const std::optional<double> s =
        EdgeOffset(gray, p, normal, range, options.min_gradient);
    if (!s) continue;
    const Eigen::Vector2d edge_px = p + *s * normal;
    const std::optional<Eigen::Vector2d> x = has_previous
                                                 ? space.FromPixelNear(edge_px, previous)
                                                 : space.FromPixel(edge_px);
    if (x) {
      points.push_back(*x);
      previous = *x;
      has_previous = true;
    }
  }
  return points;
}

}  // namespace

void MarkerEdgeRefinementOptions::Check() const {
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, search_px, search_px > 0.0);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, narrow_search_px,
                      narrow_search_px > 0.0);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, corner_margin_px,
                      corner_margin_px >= 0.0);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, corner_margin_fraction,
                      corner_margin_fraction >= 0.0 && corner_margin_fraction < 0.5);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, cells, cells >= 3);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, min_gradient, min_gradient > 0.0);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, min_points_per_side,
                      min_points_per_side >= 3);
  HOIKIT_CHECK_OPTION(MarkerEdgeRefinementOptions, max_shift_px, max_shift_px > 0.0);
}

MarkerEdgeRefinement RefineMarkerCornersFromEdges(
    const cv::Mat& gray, const Camera* camera,
    const std::array<Eigen::Vector2d, 4>& initial_px,
    const MarkerEdgeRefinementOptions& options) {
  if (gray.type() != CV_8UC1) {
    ThrowUsage("RefineMarkerCornersFromEdges: the image must be 8-bit, one channel");
  }
  const MarkerFitSpace space(camera);
  MarkerEdgeRefinement result;
  const Eigen::Vector2d centre_px =
      0.25 * (initial_px[0] + initial_px[1] + initial_px[2] + initial_px[3]);

  // Corners in pixels and fit space; pass 0 samples the chords between the initial
  // pixel corners, pass 1 the fitted sides.
  std::array<Eigen::Vector2d, 4> corners_px = initial_px, corners_fit;
  for (int k = 0; k < 4; ++k) {
    const std::optional<Eigen::Vector2d> x = space.FromPixel(initial_px[k]);
    if (!x) return result;
    corners_fit[k] = *x;
  }
  std::array<SideCurve, 4> sides;
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& a_px = corners_px[k];
      const Eigen::Vector2d& b_px = corners_px[(k + 1) % 4];
      const Eigen::Vector2d chord = b_px - a_px;
      const double length = chord.norm();
      if (length < 1e-6) return result;
      // The border's width across this side: the marker's extent / cells.
      const Eigen::Vector2d across(-chord.y() / length, chord.x() / length);
      const double extent = 0.5 * (std::abs(across.dot(corners_px[(k + 2) % 4] - a_px)) +
                                   std::abs(across.dot(corners_px[(k + 3) % 4] - a_px)));
      const double range =
          std::max(0.6, std::min(pass == 0 ? options.search_px : options.narrow_search_px,
                                 0.8 * extent / options.cells));
      std::vector<Eigen::Vector2d> points;
      if (pass == 0) {
        points = EdgePoints(
            gray, space, [&](double t) { return Eigen::Vector2d(a_px + t * chord); },
            length, centre_px, range, options);
      } else {
        const SideCurve& side = sides[k];
        const double s0 = side.S(corners_fit[k]), s1 = side.S(corners_fit[(k + 1) % 4]);
        points = EdgePoints(
            gray, space,
            [&](double t) { return space.ToPixel(side.At(s0 + t * (s1 - s0))); }, length,
            centre_px, range, options);
      }
      const Eigen::Vector2d u = (corners_fit[(k + 1) % 4] - corners_fit[k]).normalized();
      // Residuals below 0.05 px are never trimmed (noise-free images).
      const double floor = 0.05 / space.PixelsPerUnit(corners_fit[k]);
      const std::optional<SideCurve> side =
          FitSide(points, corners_fit[k], u, camera == nullptr, floor,
                  options.min_points_per_side);
      if (!side) return result;
      sides[k] = *side;
      result.points_per_side[k] = side->points;
    }
    std::array<Eigen::Vector2d, 4> next_fit;
    for (int k = 0; k < 4; ++k) {
      // Corner k joins side k-1 (corners k-1 -> k) and side k (k -> k+1).
      const std::optional<Eigen::Vector2d> x = Intersect(sides[(k + 3) % 4], sides[k]);
      if (!x) return result;
      next_fit[k] = *x;
      corners_px[k] = space.ToPixel(*x);
      if (!corners_px[k].allFinite()) return result;
    }
    corners_fit = next_fit;
  }

  const double width = gray.cols, height = gray.rows;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& p = corners_px[k];
    if ((p - initial_px[k]).norm() > options.max_shift_px) return result;
    if (p.x() < -0.5 || p.y() < -0.5 || p.x() > width - 0.5 || p.y() > height - 0.5) {
      return result;
    }
    // Each side's offset error moves the corner along the other side, divided by
    // the sine of the angle between them.
    const SideCurve& a = sides[(k + 3) % 4];
    const SideCurve& b = sides[k];
    const Eigen::Vector2d ga = a.Gradient(corners_fit[k]).normalized();
    const Eigen::Vector2d gb = b.Gradient(corners_fit[k]).normalized();
    const double sin_angle = std::max(0.05, std::abs(ga.x() * gb.y() - ga.y() * gb.x()));
    const double var = 0.5 * (a.OffsetVariance(a.S(corners_fit[k])) +
                              b.OffsetVariance(b.S(corners_fit[k])));
    result.corner_sigma_px[k] =
        std::sqrt(var) / sin_angle * space.PixelsPerUnit(corners_fit[k]);
  }
  result.corners_px = corners_px;
  result.ok = true;
  return result;
}

}  // namespace hoikit
