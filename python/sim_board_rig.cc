// The shared-board rig world (sim/board_rig_world.h) as arrays, without images: the
// rig, the board's pose per moment, and per moment and camera the exact projections of
// the board's corners with their visibility, the truth `hoikit simulate board-rig`
// writes beside its rendered images (ground_truth/: corners, visibility.csv).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>

#include "arrays.h"
#include "hoikit/sim/board_rig_world.h"
#include "hoikit/sim/visible_corners.h"
#include "options.h"

namespace hoikit::python {
namespace {

void BindBoardRigOptions(py::module_& m) {
  using W = WideCameraOptions;
  py::class_<W>(m, "WideCameraOptions", "sim/wide_camera.h's nominal wide lens.")
      .def(py::init<>())
      .def_readwrite("width", &W::width, "pixels")
      .def_readwrite("height", &W::height, "pixels")
      .def_readwrite("focal_over_width", &W::focal_over_width, "focal length / width")
      .def_readwrite("k1", &W::k1)
      .def_readwrite("k2", &W::k2)
      .def_readwrite("k3", &W::k3)
      .def_readwrite("variation", &W::variation, "relative per-camera variation")
      .def_readwrite("principal_offset", &W::principal_offset, "fraction of the size")
      .def_readwrite("tangential", &W::tangential, "|p1|, |p2| at most");
  using V = CalibViewsOptions;
  py::class_<V>(m, "CalibViewsOptions", "sim/calib_views.h's board views (the 9 x 6 x 30 mm "
                "chessboard; set BoardRigWorldOptions.target for another board).")
      .def(py::init<>())
      .def_readwrite("board_margin_m", &V::board_margin_m, "white border, metres")
      .def_readwrite("views", &V::views)
      .def_readwrite("min_distance_m", &V::min_distance_m, "board centre from the camera")
      .def_readwrite("max_distance_m", &V::max_distance_m)
      .def_readwrite("max_tilt_rad", &V::max_tilt_rad)
      .def_readwrite("max_obliquity_rad", &V::max_obliquity_rad)
      .def_readwrite("edge_margin_px", &V::edge_margin_px);
  using O = BoardRigWorldOptions;
  py::class_<O>(m, "BoardRigWorldOptions", "sim/board_rig_world.h's options (SI units).")
      .def(py::init<>())
      .def_readwrite("seed", &O::seed)
      .def_readwrite("cameras", &O::cameras, "2..8, named cam0, cam1, ...")
      .def_readwrite("moments", &O::moments, "board positions, images per camera")
      .def_readwrite("lens", &O::lens)
      .def_readwrite("arc_radius_m", &O::arc_radius_m)
      .def_readwrite("arc_span_rad", &O::arc_span_rad)
      .def_readwrite("volume_half_x_m", &O::volume_half_x_m)
      .def_readwrite("volume_half_y_m", &O::volume_half_y_m)
      .def_readwrite("volume_half_z_m", &O::volume_half_z_m)
      .def_readwrite("shared_max_tilt_rad", &O::shared_max_tilt_rad)
      .def_readwrite("board", &O::board)
      .def_readwrite("target", &O::target, "another CalibrationBoard to move, or None");
}

}  // namespace

void BindSimBoardRig(py::module_& m) {
  BindBoardRigOptions(m);
  m.def("board_rig_world", [](py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<BoardRigWorldOptions>(
              kwargs, {{"lens_", "lens"}, {"board_", "board"}});
          BoardRigWorld world;
          const CalibrationBoard board = options.Target();
          const py::ssize_t n = options.moments, c = options.cameras, k = board.NumCorners();
          Array pixels = NewArray({n, c, k, 2}), ref_from_board = NewArray({n, 4, 4});
          Array corners_in_ref = NewArray({n, k, 3});
          py::array_t<bool> visible({n, c, k}), full_view({n, c});
          py::array_t<std::int32_t> target_camera(n);
          std::fill(pixels.mutable_data(), pixels.mutable_data() + pixels.size(),
                    std::numeric_limits<double>::quiet_NaN());
          {
            py::gil_scoped_release release;
            world = MakeBoardRigWorld(options);
            for (py::ssize_t i = 0; i < n; ++i) {
              const BoardMoment& moment = world.moments[i];
              const Scene scene = world.SceneAtMoment(static_cast<int>(i));
              const Eigen::Vector3d normal =
                  moment.ref_from_board.RotationMatrix() * board.FrontNormalInBoard();
              Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(
                  ref_from_board.mutable_data() + i * 16) = moment.ref_from_board.ToMatrix4();
              target_camera.mutable_data()[i] = moment.target_camera;
              for (py::ssize_t j = 0; j < k; ++j) {
                Eigen::Map<Eigen::Vector3d>(corners_in_ref.mutable_data() + (i * k + j) * 3) =
                    moment.ref_from_board * board.CornerInBoard(static_cast<int>(j));
              }
              for (py::ssize_t cam = 0; cam < c; ++cam) {
                const RigCamera& rc = world.rig.cameras[cam];
                full_view.mutable_data()[i * c + cam] = moment.full_view[cam];
                for (py::ssize_t j = 0; j < k; ++j) {
                  const py::ssize_t at = (i * c + cam) * k + j;
                  Eigen::Vector2d pixel;
                  const bool seen = IsPointVisible(
                      scene, rc.cam_from_rig, rc.camera, world.valid_radius[cam],
                      Eigen::Map<const Eigen::Vector3d>(corners_in_ref.data() + (i * k + j) * 3),
                      normal, &pixel);
                  visible.mutable_data()[at] = seen;
                  if (seen) Eigen::Map<Eigen::Vector2d>(pixels.mutable_data() + 2 * at) = pixel;
                }
              }
            }
          }
          py::dict d;
          d["rig"] = world.rig;
          d["board"] = board;
          d["ref_from_stage"] = world.ref_from_stage;
          d["valid_radius"] = world.valid_radius;
          d["ref_from_board"] = ref_from_board;
          d["target_camera"] = target_camera;
          d["full_view"] = full_view;
          d["corners_in_ref"] = corners_in_ref;
          d["pixels"] = pixels;
          d["visible"] = visible;
          return Namespace(d);
        }, R"doc(
A multi-camera rig calibrated with a shared board (sim/board_rig_world.h), without its
images: 2-8 cameras on an arc converging on a working volume, each with its own wide
lens, and a chessboard (or `target`) moved through the volume, every camera capturing
every moment. Moments: one shared (anywhere in the volume, seen by as many cameras as
possible) to two coverage ones (close to one camera, in an outer zone of its image).
Frames: "ref" is cam0's (OpenCV axes), metres. Keywords: BoardRigWorldOptions (seed=1,
cameras=4, moments=48, ...); lens_* and board_* set the nested WideCameraOptions and
CalibViewsOptions. Returns a namespace: rig (cam_from_rig = cam_from_ref), board,
ref_from_stage, valid_radius (per camera, normalised radius of the lens' field of view),
ref_from_board (N, 4, 4), target_camera (N,) (-1: shared), full_view (N, C),
corners_in_ref (N, K, 3), pixels (N, C, K, 2) exact projections, NaN where not visible,
visible (N, C, K): in front, inside the image and field of view, facing the camera and
not hidden.)doc");
}

}  // namespace hoikit::python
