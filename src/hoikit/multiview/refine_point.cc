#include "hoikit/multiview/refine_point.h"

// GCC 12 reports a false -Wmaybe-uninitialized inside TinySolver::Solve (cost_ is
// written by Update before it is read).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>
#pragma GCC diagnostic pop

#include <array>
#include <cmath>

#include "hoikit/camera/camera_models.h"
#include "hoikit/core/check.h"

namespace hoikit {
namespace {

constexpr int kMaxCameraParams = 16;

// Residuals sqrt(w_i) (proj_i(x) - pixel_i) for the selected views.
class WeightedReprojection {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = 3 };

  WeightedReprojection(const ViewSet& views,
                       std::span<const ViewObservation> observations, std::uint64_t mask,
                       bool weight_by_score)
      : views_(views), observations_(observations) {
    for (std::size_t i = 0; i < observations.size(); ++i) {
      if (!(mask >> i & 1)) continue;
      const double w = weight_by_score ? observations[i].score : 1.0;
      index_[count_] = static_cast<int>(i);
      sqrt_weight_[count_] = std::sqrt(w > 0.0 ? w : 0.0);
      ++count_;
    }
  }

  int NumResiduals() const { return 2 * count_; }
  int count() const { return count_; }

  template <typename T>
  bool operator()(const T* x, T* residuals) const {
    for (int k = 0; k < count_; ++k) {
      const ViewObservation& o = observations_[index_[k]];
      const View& v = views_.views[o.view];
      T x_in_cam[3];
      for (int r = 0; r < 3; ++r) {
        x_in_cam[r] = T(v.rotation(r, 0)) * x[0] + T(v.rotation(r, 1)) * x[1] +
                      T(v.rotation(r, 2)) * x[2] + T(v.translation(r));
      }
      if (!(x_in_cam[2] > T(0))) return false;
      std::array<T, kMaxCameraParams> params;
      const std::size_t num_params = v.camera.params.size();
      for (std::size_t p = 0; p < num_params; ++p) params[p] = T(v.camera.params[p]);
      T pixel[2] = {T(0), T(0)};
      ImgFromCamWithModel(v.camera.model, params.data(), x_in_cam, pixel);
      const T w(sqrt_weight_[k]);
      residuals[2 * k] = w * (pixel[0] - T(o.pixel.x()));
      residuals[2 * k + 1] = w * (pixel[1] - T(o.pixel.y()));
    }
    return true;
  }

 private:
  const ViewSet& views_;
  std::span<const ViewObservation> observations_;
  std::array<int, kMaxViewsPerPoint> index_{};
  std::array<double, kMaxViewsPerPoint> sqrt_weight_{};
  int count_ = 0;
};

}  // namespace

void PointRefinementOptions::Check() const {
  HOIKIT_CHECK_OPTION(PointRefinementOptions, max_iterations, max_iterations >= 1);
  HOIKIT_CHECK_OPTION(PointRefinementOptions, min_depth, min_depth >= 0.0);
}

bool RefinePoint(const ViewSet& views, std::span<const ViewObservation> observations,
                 std::uint64_t mask, const PointRefinementOptions& options,
                 Eigen::Vector3d* point_in_rig) {
  const WeightedReprojection cost(views, observations, mask, options.weight_by_score);
  if (cost.count() < 2) return false;
  using AutoDiff =
      ceres::TinySolverAutoDiffFunction<WeightedReprojection, Eigen::Dynamic, 3>;
  const AutoDiff function(cost);
  ceres::TinySolver<AutoDiff> solver;
  solver.options.max_num_iterations = options.max_iterations;
  // Stop at 1e-7 relative change of the point (sub-micrometre at a metre).
  solver.options.parameter_tolerance = 1e-7;
  solver.options.function_tolerance = 1e-8;
  Eigen::Vector3d x = *point_in_rig;
  solver.Solve(function, &x);
  if (!x.allFinite()) return false;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (!(mask >> i & 1)) continue;
    const View& v = views.views[observations[i].view];
    if (!(v.rotation.row(2).dot(x) + v.translation.z() > options.min_depth)) return false;
  }
  *point_in_rig = x;
  return true;
}

}  // namespace hoikit
