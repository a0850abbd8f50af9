// Triangulation: geometry/triangulation.h (one point, linear, from normalised
// coordinates) and multiview/batch_triangulation.h (RANSAC or best subset over many
// points from pixels, in parallel, with the noise-adaptive second pass).
#include "triangulation.h"  // BindRobust

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/geometry/triangulation.h"
#include "hoikit/multiview/batch_triangulation.h"
#include "options.h"

namespace hoikit::python {
namespace {

std::vector<Eigen::Matrix<double, 3, 4>> CamsFromWorld(py::handle obj) {
  Array a = AsArray(obj, "cams_from_world", {-1, 3, 4}, "(V, 3, 4)");
  RequireFinite(a, "cams_from_world");
  std::vector<Eigen::Matrix<double, 3, 4>> out(a.shape(0));
  for (py::ssize_t v = 0; v < a.shape(0); ++v) {
    out[v] = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(a.data() + 12 * v);
  }
  return out;
}

void BindPlain(py::module_& m) {
  py::enum_<TriangulationStatus>(m, "TriangulationStatus")
      .value("success", TriangulationStatus::kSuccess)
      .value("too_few_views", TriangulationStatus::kTooFewViews)
      .value("invalid_input", TriangulationStatus::kInvalidInput)
      .value("degenerate", TriangulationStatus::kDegenerate)
      .value("small_ray_angle", TriangulationStatus::kSmallRayAngle)
      .value("behind_camera", TriangulationStatus::kBehindCamera);
  py::enum_<LinearTriangulationMethod>(m, "LinearTriangulationMethod")
      .value("conditioned_dlt", LinearTriangulationMethod::kConditionedDlt)
      .value("normal_equations", LinearTriangulationMethod::kNormalEquations);

  py::class_<TriangulationOptions>(m, "TriangulationOptions", R"doc(
Options of the linear triangulation (geometry/triangulation.h):
  method: conditioned_dlt (Hartley & Zisserman §12.2 with Hartley-Sturm reweighting,
    as accurate as the maximum-likelihood point) or normal_equations (cheaper).
  min_depth: smallest accepted depth in every view, metres (0).
  min_ray_angle: smallest accepted triangulation angle, radians (0).
  reweighting_iterations: Hartley-Sturm re-solves weighted by 1 / depth (3).)doc")
      .def(py::init<>())
      .def_readwrite("method", &TriangulationOptions::method)
      .def_readwrite("min_depth", &TriangulationOptions::min_depth)
      .def_readwrite("min_ray_angle", &TriangulationOptions::min_ray_angle)
      .def_readwrite("reweighting_iterations", &TriangulationOptions::reweighting_iterations)
      .def("check", &TriangulationOptions::Check);

  py::class_<TriangulationResult>(m, "TriangulationResult")
      .def_readonly("status", &TriangulationResult::status)
      .def_readonly("point_in_world", &TriangulationResult::point_in_world,
                    "metres; zero unless ok")
      .def_readonly("max_ray_angle", &TriangulationResult::max_ray_angle, "radians")
      .def_readonly("rms_reprojection_error", &TriangulationResult::rms_reprojection_error,
                    "normalised image units (times the focal length: pixels)")
      .def_property_readonly("ok", &TriangulationResult::ok)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "TriangulationResult",
                      {"status", "point_in_world", "max_ray_angle", "rms_reprojection_error"});
      });

  m.def("triangulate_point", [](py::handle cams, py::handle normalised, py::kwargs kwargs) {
          const auto cams_from_world = CamsFromWorld(cams);
          Array x = AsArray(normalised, "points_normalised", {-1, 2}, "(V, 2)");
          if (x.shape(0) != static_cast<py::ssize_t>(cams_from_world.size())) {
            throw py::value_error("points_normalised: expected one row per camera (" +
                                  std::to_string(cams_from_world.size()) + "), got " +
                                  std::to_string(x.shape(0)));
          }
          const auto options = OptionsFromKwargs<TriangulationOptions>(kwargs);
          std::vector<Eigen::Vector2d> points(x.shape(0));
          for (py::ssize_t v = 0; v < x.shape(0); ++v) points[v] = Rows<2>(x).row(v);
          return TriangulatePoint(cams_from_world, points, options);
        }, py::arg("cams_from_world"), py::arg("points_normalised"), R"doc(
Triangulates one point seen in V >= 2 views: cams_from_world (V, 3, 4) [R | t]
(x_in_cam = R x_in_world + t, metres), the point's undistorted normalised coordinates
(V, 2) (Camera.unproject). Keywords: the fields of TriangulationOptions. A failure is a
status (the point zero), never NaN.)doc");

  m.def("triangulate_points", [](py::handle cams, py::handle normalised, py::object observed,
                                 py::kwargs kwargs) {
          const auto cams_from_world = CamsFromWorld(cams);
          const py::ssize_t num_views = static_cast<py::ssize_t>(cams_from_world.size());
          Array x = AsArray(normalised, "points_normalised", {-1, num_views, 2}, "(N, V, 2)");
          const py::ssize_t n = x.shape(0);
          std::vector<char> used(n * num_views, 1);
          if (!observed.is_none()) {
            auto mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(observed);
            if (!mask || mask.ndim() != 2 || mask.shape(0) != n || mask.shape(1) != num_views) {
              throw py::value_error("observed: expected a boolean array of shape (N, V)");
            }
            for (py::ssize_t i = 0; i < n * num_views; ++i) used[i] = mask.data()[i];
          }
          const auto options = OptionsFromKwargs<TriangulationOptions>(kwargs);
          Array points = NewArray({n, 3});
          py::array_t<std::int8_t> status(n);
          Array angle = NewArray({n});
          Array rms = NewArray({n});
          const double* xd = x.data();
          double* pd = points.mutable_data();
          {
            py::gil_scoped_release release;
            std::vector<Eigen::Matrix<double, 3, 4>> cams;
            std::vector<Eigen::Vector2d> obs;
            for (py::ssize_t p = 0; p < n; ++p) {
              cams.clear();
              obs.clear();
              for (py::ssize_t v = 0; v < num_views; ++v) {
                if (!used[p * num_views + v]) continue;
                cams.push_back(cams_from_world[v]);
                obs.emplace_back(xd[(p * num_views + v) * 2], xd[(p * num_views + v) * 2 + 1]);
              }
              const TriangulationResult r = TriangulatePoint(cams, obs, options);
              Eigen::Map<Eigen::Vector3d>(pd + 3 * p) = r.point_in_world;
              status.mutable_data()[p] = static_cast<std::int8_t>(r.status);
              angle.mutable_data()[p] = r.max_ray_angle;
              rms.mutable_data()[p] = r.rms_reprojection_error;
            }
          }
          py::dict out;
          out["points_in_world"] = points;
          out["status"] = status;
          out["max_ray_angle"] = angle;
          out["rms_reprojection_error"] = rms;
          return out;
        }, py::arg("cams_from_world"), py::arg("points_normalised"),
        py::arg("observed") = py::none(), R"doc(
triangulate_point for N points at once (no Python per point, the GIL released):
points_normalised (N, V, 2), `observed` (N, V) booleans (default all). Returns a dict of
arrays: points_in_world (N, 3), status (N,) int8 (TriangulationStatus values; 0 =
success), max_ray_angle (N,), rms_reprojection_error (N,).)doc");
}

}  // namespace

void BindTriangulation(py::module_& m) {
  BindPlain(m);
  BindRobust(m);
}

}  // namespace hoikit::python
