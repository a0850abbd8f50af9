// multiview/robust_point.h and batch_triangulation.h: RANSAC (or best subset)
// triangulation of many points from pixels, with per-view validity flags (seed 003
// C.2, Eq. 3) and the noise-adaptive second pass.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "hoikit/camera/rig.h"
#include "hoikit/multiview/observation.h"
#include "hoikit/multiview/robust_point.h"
#include "arrays.h"
#include "options.h"
#include "triangulation.h"

namespace hoikit::python {

PixelObservations BuildPointBatch(const ViewSet& views, py::handle pixels, py::handle scores) {
  const py::ssize_t num_views = views.size();
  Array px = AsArray(pixels, "pixels", {-1, num_views, 2}, "(P, V, 2) with V the rig's cameras");
  const py::ssize_t n = px.shape(0);
  // A default-constructed array_t is an empty array, not a null one: `has_scores` says.
  const bool has_scores = !scores.is_none();
  Array sc;
  if (has_scores) {
    sc = AsArray(scores, "scores", {n, num_views}, "(P, V)");
    RequireFinite(sc, "scores");
  }
  if (num_views > kMaxViewsPerPoint) {
    throw py::value_error("pixels: at most " + std::to_string(kMaxViewsPerPoint) + " views");
  }
  PixelObservations out;
  out.views_of_point.resize(n);
  const double* d = px.data();
  for (py::ssize_t p = 0; p < n; ++p) {
    for (py::ssize_t v = 0; v < num_views; ++v) {
      const double* u = d + (p * num_views + v) * 2;
      const bool finite = std::isfinite(u[0]) && std::isfinite(u[1]);
      double score = 1.0;
      if (has_scores) {
        score = sc.data()[p * num_views + v];
        if (score <= 0.0) continue;
        if (!finite) {
          throw py::value_error("pixels[" + std::to_string(p) + ", " + std::to_string(v) +
                                "]: not finite where scores > 0");
        }
      } else if (!finite) {
        continue;
      }
      ViewObservation observation;
      if (!MakeObservation(views, static_cast<int>(v), Eigen::Vector2d(u[0], u[1]), score,
                           &observation)) {
        ++out.undistortion_failures;
        continue;
      }
      out.batch.observations.push_back(observation);
      out.views_of_point[p].push_back(static_cast<int>(v));
    }
    out.batch.EndPoint();
  }
  return out;
}

py::object RobustResult(const BatchTriangulation& result, const PixelObservations& obs,
                        int num_views) {
  const py::ssize_t n = static_cast<py::ssize_t>(result.points.size());
  Array points = NewArray({n, 3});
  py::array_t<bool> ok(n);
  py::array_t<std::int8_t> status(n);
  py::array_t<bool> valid({n, static_cast<py::ssize_t>(num_views)});
  py::array_t<int> num_valid(n);
  Array error = NewArray({n});
  py::array_t<int> hypotheses(n);
  std::fill(valid.mutable_data(), valid.mutable_data() + valid.size(), false);
  for (py::ssize_t p = 0; p < n; ++p) {
    const RobustPoint& r = result.points[p];
    Eigen::Map<Eigen::Vector3d>(points.mutable_data() + 3 * p) = r.point_in_rig;
    ok.mutable_data()[p] = r.ok();
    status.mutable_data()[p] = static_cast<std::int8_t>(r.status);
    for (std::size_t i = 0; i < obs.views_of_point[p].size(); ++i) {
      if (r.valid >> i & 1) valid.mutable_data()[p * num_views + obs.views_of_point[p][i]] = true;
    }
    num_valid.mutable_data()[p] = r.num_valid;
    error.mutable_data()[p] = r.reprojection_error_px;
    hypotheses.mutable_data()[p] = r.num_hypotheses;
  }
  py::dict out;
  out["points_in_rig"] = points;
  out["ok"] = ok;
  out["status"] = status;
  out["valid"] = valid;
  out["num_valid"] = num_valid;
  out["reprojection_error_px"] = error;
  out["num_hypotheses"] = hypotheses;
  out["summary"] = result.summary;
  out["undistortion_failures"] = obs.undistortion_failures;
  return Namespace(out);
}

void BindRobust(py::module_& m) {
  py::enum_<RobustMethod>(m, "RobustMethod")
      .value("ransac", RobustMethod::kRansac)
      .value("subset", RobustMethod::kBestSubset);
  py::enum_<PointStatus>(m, "PointStatus")
      .value("ok", PointStatus::kOk)
      .value("too_few_views", PointStatus::kTooFewViews)
      .value("no_consensus", PointStatus::kNoConsensus);

  py::class_<PointRefinementOptions>(m, "PointRefinementOptions")
      .def(py::init<>())
      .def_readwrite("max_iterations", &PointRefinementOptions::max_iterations)
      .def_readwrite("weight_by_score", &PointRefinementOptions::weight_by_score)
      .def_readwrite("min_depth", &PointRefinementOptions::min_depth);
  using R = RobustTriangulationOptions;
  py::class_<R>(m, "RobustTriangulationOptions",
                "Options of the robust triangulation of one point (robust_point.h).")
      .def(py::init<>())
      .def_readwrite("method", &R::method)
      .def_readwrite("inlier_radius_px", &R::inlier_radius_px)
      .def_readwrite("exhaustive_pairs", &R::exhaustive_pairs)
      .def_readwrite("max_hypotheses", &R::max_hypotheses)
      .def_readwrite("confidence", &R::confidence)
      .def_readwrite("min_ray_angle", &R::min_ray_angle)
      .def_readwrite("min_depth", &R::min_depth)
      .def_readwrite("refine", &R::refine)
      .def_readwrite("refinement", &R::refinement)
      .def_readwrite("max_rounds", &R::max_rounds)
      .def_readwrite("subset_max_error_px", &R::subset_max_error_px)
      .def_readwrite("max_subsets", &R::max_subsets);
  py::class_<AdaptiveRadiusOptions>(m, "AdaptiveRadiusOptions")
      .def(py::init<>())
      .def_readwrite("enabled", &AdaptiveRadiusOptions::enabled)
      .def_readwrite("sigmas", &AdaptiveRadiusOptions::sigmas)
      .def_readwrite("min_radius_px", &AdaptiveRadiusOptions::min_radius_px)
      .def_readwrite("min_samples", &AdaptiveRadiusOptions::min_samples);
  py::class_<BatchTriangulationOptions>(m, "BatchTriangulationOptions")
      .def(py::init<>())
      .def_readwrite("point", &BatchTriangulationOptions::point)
      .def_readwrite("adaptive", &BatchTriangulationOptions::adaptive)
      .def_readwrite("seed", &BatchTriangulationOptions::seed)
      .def("check", &BatchTriangulationOptions::Check);
  using S = BatchTriangulationSummary;
  py::class_<S>(m, "BatchTriangulationSummary")
      .def_readonly("num_points", &S::num_points)
      .def_readonly("num_ok", &S::num_ok)
      .def_readonly("num_too_few_views", &S::num_too_few_views)
      .def_readonly("num_no_consensus", &S::num_no_consensus)
      .def_readonly("num_observations", &S::num_observations)
      .def_readonly("num_valid_observations", &S::num_valid_observations)
      .def_readonly("num_hypotheses", &S::num_hypotheses)
      .def_readonly("noise_sigma_px", &S::noise_sigma_px, "per view, pixels")
      .def_readonly("radius_px", &S::radius_px, "per view, pixels")
      .def_readonly("seconds", &S::seconds, "wall-clock time of both passes")
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "BatchTriangulationSummary",
                      {"num_points", "num_ok", "num_too_few_views", "num_no_consensus",
                       "num_observations", "num_valid_observations", "seconds"});
      });

  m.def("triangulate_robust", [](const Rig& rig, py::handle pixels, py::handle scores,
                                 py::kwargs kwargs) {
          py::object options_object = py::cast(BatchTriangulationOptions{});
          // The point's fields flat, the adaptive pass's with "adaptive_".
          py::kwargs point_kwargs, batch_kwargs;
          for (auto item : kwargs) {
            const std::string key = item.first.cast<std::string>();
            (key == "seed" || key.rfind("adaptive_", 0) == 0 ? batch_kwargs : point_kwargs)[item.first] =
                item.second;
          }
          ApplyKwargs(options_object, batch_kwargs, {{"adaptive_", "adaptive"}});
          py::object point = options_object.attr("point");
          ApplyKwargs(point, point_kwargs, {{"refinement_", "refinement"}});
          options_object.attr("point") = point;
          const auto options = options_object.cast<BatchTriangulationOptions>();
          options.Check();
          const ViewSet views = ViewSet::FromRig(rig);
          const PixelObservations obs = BuildPointBatch(views, pixels, scores);
          BatchTriangulation result;
          {
            py::gil_scoped_release release;
            result = TriangulateBatch(views, obs.batch, options);
          }
          return RobustResult(result, obs, views.size());
        }, py::arg("rig"), py::arg("pixels"), py::arg("scores") = py::none(), R"doc(
Robust triangulation of P points seen by the rig's V cameras (multiview/
batch_triangulation.h): per point RANSAC over pairs of views (or the best subset),
refined by weighted least squares, then the noise-adaptive re-classification; in
parallel, the GIL released. pixels (P, V, 2) as detected (distorted; NaN = not seen),
scores (P, V) detector confidences (<= 0 = not seen). Keywords: the fields of
RobustTriangulationOptions (method, inlier_radius_px=30, ...), of its refinement with
"refinement_", of AdaptiveRadiusOptions with "adaptive_" (adaptive_enabled=True, ...),
and seed=0. Returns a namespace of arrays: points_in_rig (P, 3) metres (zero where not
ok), ok (P,), status (P,) PointStatus values, valid (P, V) the views kept, num_valid,
reprojection_error_px (mean over valid views), num_hypotheses, and `summary`.)doc");
}

}  // namespace hoikit::python
