// The acquisition box's synthetic world (sim/box_world.h, seed 004 §4) as arrays: its
// four cameras, the markers of the panels, the object and the fingertips, the true
// poses per rotation step, and the exactly projected visible marker corners
// (sim/visible_corners.h) that `hoikit simulate box` writes as its truth.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/sim/box_world.h"
#include "hoikit/sim/visible_corners.h"
#include "hoikit/sim/wide_camera.h"
#include "options.h"

namespace hoikit::python {
namespace {

// ids (M,), corners (M, 4, 3) metres in the body's (part's) frame, parts (M,) names.
py::object MarkersOf(const MarkerMap& map) {
  const py::ssize_t n = static_cast<py::ssize_t>(map.size());
  py::array_t<int> ids(n);
  Array corners = NewArray({n, 4, 3});
  py::list parts;
  for (py::ssize_t i = 0; i < n; ++i) {
    const Marker& marker = map.markers()[i];
    ids.mutable_data()[i] = marker.id;
    for (int k = 0; k < 4; ++k) {
      Eigen::Map<Eigen::Vector3d>(corners.mutable_data() + (4 * i + k) * 3) =
          marker.corners_in_body[k];
    }
    parts.append(marker.part);
  }
  py::dict d;
  d["ids"] = ids;
  d["corners"] = corners;
  d["parts"] = parts;
  return Namespace(d);
}

Array Matrices(const std::vector<Rigid3d>& poses) {
  Array out = NewArray({static_cast<py::ssize_t>(poses.size()), 4, 4});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data() + 16 * i) =
        poses[i].ToMatrix4();
  }
  return out;
}

struct BoxWorldHandle {
  std::shared_ptr<const BoxWorld> world;
};

// The visible corners of every marker at `step` in camera `c`: ids (K,), corner (K,)
// 0..3, pixels (K, 2), body (K,) 0 box, 1 object, 2-5 thumb..pinky.
py::object VisibleCorners(const BoxWorld& world, int step, int c) {
  if (step < 0 || step >= world.options.steps) {
    throw py::value_error("step: expected 0.." + std::to_string(world.options.steps - 1));
  }
  if (c < 0 || c >= static_cast<int>(world.rig.cameras.size())) {
    throw py::value_error("camera: expected 0.." + std::to_string(world.rig.cameras.size() - 1));
  }
  std::vector<CornerPixel> visible;
  std::vector<int> body;
  {
    py::gil_scoped_release release;
    const Scene scene = world.SceneAtStep(step);
    const RigCamera& cam = world.rig.cameras[c];
    const double valid = MonotonicRadius(cam.camera);
    auto append = [&](const MarkerMap& map, const Rigid3d& box_from_body, int b) {
      AppendVisibleMarkerCorners(scene, cam.cam_from_rig, cam.camera, valid, map,
                                 box_from_body, &visible);
      body.resize(visible.size(), b);
    };
    append(world.box_markers, Rigid3d(), 0);
    append(world.object_markers, world.box_from_object[step], 1);
    for (int f = 0; f < 4; ++f) {
      append(world.fingertip_markers.Part(kFingerNames[f]),
             world.box_from_object[step] * world.object_from_finger[step][f], 2 + f);
    }
  }
  const py::ssize_t n = static_cast<py::ssize_t>(visible.size());
  py::array_t<int> ids(n), corner(n), bodies(n);
  Array pixels = NewArray({n, 2});
  for (py::ssize_t i = 0; i < n; ++i) {
    ids.mutable_data()[i] = visible[i].id;
    corner.mutable_data()[i] = visible[i].corner;
    bodies.mutable_data()[i] = body[i];
    pixels.mutable_data()[2 * i] = visible[i].pixel.x();
    pixels.mutable_data()[2 * i + 1] = visible[i].pixel.y();
  }
  py::dict d;
  d["ids"] = ids;
  d["corner"] = corner;
  d["pixels"] = pixels;
  d["body"] = bodies;
  return Namespace(d);
}

}  // namespace

void BindSimBox(py::module_& m) {
  using O = BoxWorldOptions;
  py::class_<O>(m, "BoxWorldOptions", "sim/box_world.h's options (metres, radians).")
      .def(py::init<>())
      .def_readwrite("seed", &O::seed)
      .def_readwrite("steps", &O::steps, "rotation steps over 360 degrees")
      .def_readwrite("dictionary", &O::dictionary)
      .def_readwrite("box_size_m", &O::box_size_m)
      .def_readwrite("panel_marker_side_m", &O::panel_marker_side_m)
      .def_readwrite("object_marker_side_m", &O::object_marker_side_m)
      .def_readwrite("fingertip_side_m", &O::fingertip_side_m)
      .def_readwrite("fingertip_marker_side_m", &O::fingertip_marker_side_m)
      .def_readwrite("pad_m", &O::pad_m)
      .def_readwrite("thumb_shift_m", &O::thumb_shift_m)
      .def_readwrite("thumb_twist_rad", &O::thumb_twist_rad);

  py::class_<BoxWorldHandle>(m, "BoxWorld", R"doc(
The acquisition box of seed 004 §4 with exact truth (sim/box_world.h). Box frame:
origin at the centre of the interior, z up, y from the front panel to the rear
opening. Five panels carry 4x4 ArUco markers (front 0-15, left 16-31, right 32-47,
top 48-63, bottom 64-79); four cameras look at the centre; the gripper turns the
object about the y axis, one step of 360 deg / steps at a time.)doc")
      .def_property_readonly("rig", [](const BoxWorldHandle& h) { return h.world->rig; },
                             "cam_from_rig = cam_from_box")
      .def_property_readonly("box_markers",
                             [](const BoxWorldHandle& h) { return MarkersOf(h.world->box_markers); },
                             "ids (M,), corners (M, 4, 3) in the box frame (ArUco order)")
      .def_property_readonly(
          "object_markers", [](const BoxWorldHandle& h) { return MarkersOf(h.world->object_markers); },
          "corners in the object frame")
      .def_property_readonly(
          "fingertip_markers",
          [](const BoxWorldHandle& h) { return MarkersOf(h.world->fingertip_markers); },
          "corners in each finger's frame; parts names the finger")
      .def_property_readonly("rotation_rad", [](const BoxWorldHandle& h) { return h.world->rotation_rad; })
      .def_property_readonly("box_from_object",
                             [](const BoxWorldHandle& h) { return Matrices(h.world->box_from_object); },
                             "(S, 4, 4) per step")
      .def_property_readonly("object_from_finger", [](const BoxWorldHandle& h) {
          std::vector<Rigid3d> all;
          for (const auto& step : h.world->object_from_finger) all.insert(all.end(), step.begin(), step.end());
          Array out = Matrices(all);
          out.resize({static_cast<py::ssize_t>(h.world->object_from_finger.size()), py::ssize_t{4},
                      py::ssize_t{4}, py::ssize_t{4}});
          return out;
        }, "(S, 4, 4, 4): per step, thumb, index, middle, pinky")
      .def("visible_corners", [](const BoxWorldHandle& h, int step, int camera) {
          return VisibleCorners(*h.world, step, camera);
        }, py::arg("step"), py::arg("camera"), R"doc(
The marker corners camera `camera` (rig index) sees at `step`, projected exactly: in
front of it, inside the image and the lens' field of view, facing it and not hidden.
Returns ids (K,), corner (K,) 0..3 in ArUco order, pixels (K, 2), body (K,): 0 the
box, 1 the object, 2..5 the thumb, index, middle and pinky fingertips.)doc")
      .def("__repr__", [](const BoxWorldHandle& h) {
        return "BoxWorld(steps=" + std::to_string(h.world->options.steps) +
               ", cameras=" + std::to_string(h.world->rig.cameras.size()) +
               ", box_markers=" + std::to_string(h.world->box_markers.size()) + ")";
      });

  m.def("box_world", [](py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<BoxWorldOptions>(kwargs);
          py::gil_scoped_release release;
          return BoxWorldHandle{std::make_shared<const BoxWorld>(MakeBoxWorld(options))};
        }, "The box world (BoxWorld) for BoxWorldOptions as keywords (seed=1, steps=20, ...).");
}

}  // namespace hoikit::python
