// Intrinsic calibration from corner arrays (calib/intrinsics.h, seed 004 §5.2.1): a
// camera from views of a planar target, the views given as board points and pixels
// (CalibrationBoard.corners_in_board and detect_board give them from images).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/calib/intrinsics.h"
#include "hoikit/camera/camera_models.h"
#include "options.h"

namespace hoikit::python {
namespace {

std::vector<BoardView> Views(const py::sequence& points, const py::sequence& pixels,
                             const py::object& names) {
  if (points.size() != pixels.size()) {
    throw py::value_error("pixels: expected one (N, 2) array per view of points_in_board (" +
                          std::to_string(points.size()) + "), got " +
                          std::to_string(pixels.size()));
  }
  std::vector<BoardView> views(points.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string p_name = "points_in_board[" + std::to_string(v) + "]";
    const std::string x_name = "pixels[" + std::to_string(v) + "]";
    Array p = AsArray(points[v], p_name.c_str(), {-1, 3}, "(N, 3)");
    Array x = AsArray(pixels[v], x_name.c_str(), {p.shape(0), 2}, "(N, 2), N as its points");
    RequireFinite(p, p_name.c_str());
    RequireFinite(x, x_name.c_str());
    views[v].name = names.is_none() ? "view" + std::to_string(v)
                                    : names.cast<py::sequence>()[v].cast<std::string>();
    for (py::ssize_t i = 0; i < p.shape(0); ++i) {
      views[v].points_in_board.emplace_back(p.data()[3 * i], p.data()[3 * i + 1],
                                            p.data()[3 * i + 2]);
      views[v].pixels.emplace_back(x.data()[2 * i], x.data()[2 * i + 1]);
    }
  }
  return views;
}

py::object Summary(const IntrinsicsSummary& s) {
  py::list views;
  for (const ViewResult& v : s.views) {
    py::dict d;
    d["name"] = v.name;
    d["num_points"] = v.num_points;
    d["used"] = v.used;
    d["reject_reason"] = v.reject_reason;
    d["rms_px"] = v.rms_px;
    d["cam_from_board"] = v.cam_from_board;
    views.append(Namespace(d));
  }
  py::dict d;
  d["camera"] = s.camera;
  d["rms_px"] = s.stats.rms_px;
  d["mean_px"] = s.stats.mean_px;
  d["max_px"] = s.stats.max_px;
  d["init_rms_px"] = s.init_rms_px;
  d["init_method"] = s.init_method;
  d["views"] = views;
  d["views_used"] = s.views_used;
  d["views_rejected"] = s.views_rejected;
  d["coverage_fraction"] = s.coverage.fraction;
  d["coverage_outer_fraction"] = s.coverage.outer_fraction;
  d["corner_sigma_px"] = s.corner_sigma_px;
  // (n, n) over camera.params' order (px^2 for fx..cy); (0, 0) when singular.
  d["params_covariance"] = s.params_covariance;
  d["warnings"] = s.warnings;
  d["iterations"] = s.iterations;
  d["converged"] = s.converged;
  d["report"] = s.BriefReport();
  return Namespace(d);
}

}  // namespace

void BindIntrinsics(py::module_& m) {
  using I = IntrinsicsOptions;
  py::class_<I>(m, "IntrinsicsOptions")
      .def(py::init<>())
      .def_readwrite("min_views", &I::min_views)
      .def_readwrite("huber_px", &I::huber_px, "Huber loss scale, pixels")
      .def_readwrite("outlier_view_factor", &I::outlier_view_factor)
      .def_readwrite("outlier_view_min_rms_px", &I::outlier_view_min_rms_px)
      .def_readwrite("max_rejection_rounds", &I::max_rejection_rounds)
      .def_readwrite("max_iterations", &I::max_iterations)
      .def_readwrite("num_threads", &I::num_threads);
  m.def("calibrate_intrinsics", [](const py::sequence& points_in_board, const py::sequence& pixels,
                                   int width, int height, const std::string& model,
                                   py::object names, py::kwargs kwargs) {
          IntrinsicsOptions options = OptionsFromKwargs<IntrinsicsOptions>(kwargs);
          if (!ParseCameraModel(model, &options.model)) {
            throw py::value_error("model: expected 'opencv', 'opencv_rational' or 'fisheye', got '" +
                                  model + "'");
          }
          const std::vector<BoardView> views = Views(points_in_board, pixels, names);
          IntrinsicsSummary s;
          {
            py::gil_scoped_release release;
            s = CalibrateIntrinsics(views, width, height, options);
          }
          return Summary(s);
        }, py::arg("points_in_board"), py::arg("pixels"), py::arg("width"), py::arg("height"),
        py::arg("model") = "opencv", py::arg("names") = py::none(), R"doc(
A camera's intrinsics from views of a planar target (calib/intrinsics.h, seed 004
§5.2.1): OpenCV's calibrateCamera (cv::fisheye::calibrate for 'fisheye') initialises,
then a Ceres adjustment of the camera and every view's pose with a Huber loss refines;
views whose RMS exceeds outlier_view_factor x the median and outlier_view_min_rms_px
are dropped and the rest refined again. points_in_board: per view (N, 3) metres
(board.corners_in_board(ids)), pixels: per view (N, 2), finite. Keywords:
IntrinsicsOptions (min_views=5, huber_px=1, ...). Returns a namespace: camera, rms_px,
mean_px, max_px, init_rms_px, views (name, used, reject_reason, rms_px,
cam_from_board), views_used, views_rejected, coverage fractions, corner_sigma_px,
params_covariance ((n, n) of camera.params: fx, fy, cx, cy in px then the distortion;
(0, 0) when singular), warnings, converged, report. BadInputError when fewer than min_views are usable.)doc");
}

}  // namespace hoikit::python
