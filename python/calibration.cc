// Boards and intrinsic calibration: markers/calibration_board.h (the board kinds and
// their spec text), detect/board_detection.h (a board's corners in an image) and
// calib/intrinsics.h (a camera from views of a planar target, given as corner arrays).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/calib/intrinsics.h"
#include "hoikit/camera/camera_models.h"
#include "hoikit/detect/board_detection.h"
#include "hoikit/markers/calibration_board.h"
#include "options.h"

namespace hoikit::python {
namespace {

using Image = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// A (H, W) uint8 image in place, or (H, W, 3) BGR converted to gray.
cv::Mat GrayOf(py::handle image, Image* keep) {
  *keep = Image::ensure(image);
  if (!*keep || !(keep->ndim() == 2 || (keep->ndim() == 3 && keep->shape(2) == 3))) {
    PyErr_Clear();
    throw py::value_error("image: expected uint8 of shape (H, W) or (H, W, 3) BGR");
  }
  const int rows = static_cast<int>(keep->shape(0)), cols = static_cast<int>(keep->shape(1));
  auto* data = const_cast<std::uint8_t*>(keep->data());
  if (keep->ndim() == 2) return cv::Mat(rows, cols, CV_8UC1, data);
  cv::Mat gray;
  cv::cvtColor(cv::Mat(rows, cols, CV_8UC3, data), gray, cv::COLOR_BGR2GRAY);
  return gray;
}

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
    views.append(py::module_::import("types").attr("SimpleNamespace")(**d));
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
  d["warnings"] = s.warnings;
  d["iterations"] = s.iterations;
  d["converged"] = s.converged;
  d["report"] = s.BriefReport();
  return py::module_::import("types").attr("SimpleNamespace")(**d);
}

}  // namespace

void BindCalibration(py::module_& m) {
  py::class_<CalibrationBoard>(m, "CalibrationBoard", R"doc(
A planar calibration target (markers/calibration_board.h). Spec text:
chessboard:COLSxROWS:SQUARE_M (inner corners), charuco:COLSxROWS:SQUARE_M:MARKER_M:DICT
[:legacy] (squares; OpenCV 4.6's layout), aprilgrid:COLSxROWS:TAG_M:SPACING (Kalibr's).
Corner ids 0..num_corners-1 at known points of the board frame (metres, z = 0).)doc")
      .def(py::init([](const std::string& spec) {
             CalibrationBoard board = CalibrationBoard::Parse(spec);
             board.Check();
             return board;
           }), py::arg("spec"), "From its spec text; UsageError / BadInputError naming the field.")
      .def_property_readonly("num_corners", &CalibrationBoard::NumCorners)
      .def_property_readonly("description", &CalibrationBoard::Description)
      .def_property_readonly("order_ambiguous", &CalibrationBoard::OrderAmbiguous,
                             "a chessboard's corners may come back rotated by 180 degrees")
      .def("corners_in_board", [](const CalibrationBoard& b, py::handle ids) {
             std::vector<int> list;
             if (ids.is_none()) {
               for (int i = 0; i < b.NumCorners(); ++i) list.push_back(i);
             } else {
               list = ids.cast<std::vector<int>>();
             }
             Array out = NewArray({static_cast<py::ssize_t>(list.size()), 3});
             for (std::size_t i = 0; i < list.size(); ++i) {
               if (list[i] < 0 || list[i] >= b.NumCorners()) {
                 throw py::value_error("ids[" + std::to_string(i) + "]: expected 0.." +
                                       std::to_string(b.NumCorners() - 1));
               }
               Eigen::Map<Eigen::Vector3d>(out.mutable_data() + 3 * i) = b.CornerInBoard(list[i]);
             }
             return out;
           }, py::arg("ids") = py::none(), "Corners (N, 3) in the board frame, metres (all: ids=None).")
      .def("__repr__", [](const CalibrationBoard& b) { return "CalibrationBoard('" + b.ToString() + "')"; });

  using D = BoardDetectionOptions;
  py::class_<D>(m, "BoardDetectionOptions")
      .def(py::init<>())
      .def_readwrite("min_corners", &D::min_corners)
      .def_readwrite("window_fraction", &D::window_fraction)
      .def_readwrite("min_half_window", &D::min_half_window, "pixels")
      .def_readwrite("max_half_window", &D::max_half_window, "pixels")
      .def_readwrite("max_shift_fraction", &D::max_shift_fraction);
  m.def("detect_board", [](py::handle image, const CalibrationBoard& board, py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<BoardDetectionOptions>(kwargs);
          Image keep;
          const cv::Mat gray = GrayOf(image, &keep);
          std::optional<BoardCorners> corners;
          {
            py::gil_scoped_release release;
            corners = DetectBoard(gray, board, options);
          }
          if (!corners) return py::object(py::none());
          const py::ssize_t n = static_cast<py::ssize_t>(corners->size());
          py::array_t<int> ids(n);
          Array pixels = NewArray({n, 2});
          for (py::ssize_t i = 0; i < n; ++i) {
            ids.mutable_data()[i] = corners->ids[i];
            pixels.mutable_data()[2 * i] = corners->pixels[i].x();
            pixels.mutable_data()[2 * i + 1] = corners->pixels[i].y();
          }
          return py::object(py::make_tuple(ids, pixels));
        }, py::arg("image"), py::arg("board"), R"doc(
The board's corners in an image (detect/board_detection.h), refined to subpixel:
(ids (N,), pixels (N, 2)) in OpenCV's pixel convention, ids ascending, or None when
fewer than min_corners are found (a chessboard: not found whole). image: uint8
(H, W) gray (used in place) or (H, W, 3) BGR. Keywords: BoardDetectionOptions
(min_corners=8, window_fraction=0.75, ...).)doc");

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
warnings, converged, report. BadInputError when fewer than min_views are usable.)doc");
}

}  // namespace hoikit::python
