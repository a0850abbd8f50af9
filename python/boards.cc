// Calibration boards: markers/calibration_board.h (the board kinds and their spec
// text) and detect/board_detection.h (a board's corners in an image).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "arrays.h"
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

}  // namespace

void BindBoards(py::module_& m) {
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
}

}  // namespace hoikit::python
