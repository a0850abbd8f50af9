// The multi-view hand capture simulator (sim/hands_multiview_world.h) as arrays: the
// ring or box rig, the true keypoints per true frame, and per camera its stamped
// frames and detector-like 2D keypoints with their labels, what `hoikit simulate
// hands-multiview` writes to a session folder.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>

#include "arrays.h"
#include "hoikit/sim/hands_multiview_world.h"
#include "options.h"

namespace hoikit::python {
namespace {

// One camera: frames (F,), t (F,) seconds in its clock, pixels (F, 2, 21, 2) with NaN
// where no keypoint (side 0 left, 1 right), scores (F, 2, 21), hand_scores (F, 2) (0:
// hand not detected), labels (F, 2, 21) ViewLabel characters as bytes.
py::object CaptureOf(const std::string& name, const CameraCapture& c) {
  const py::ssize_t f = static_cast<py::ssize_t>(c.keypoints.size());
  Array pixels = NewArray({f, 2, 21, 2});
  Array scores = NewArray({f, 2, 21});
  Array hand_scores = NewArray({f, 2});
  py::array_t<std::uint8_t> labels({f, py::ssize_t{2}, py::ssize_t{21}});
  std::fill(pixels.mutable_data(), pixels.mutable_data() + pixels.size(),
            std::numeric_limits<double>::quiet_NaN());
  std::fill(scores.mutable_data(), scores.mutable_data() + scores.size(), 0.0);
  std::fill(hand_scores.mutable_data(), hand_scores.mutable_data() + hand_scores.size(), 0.0);
  std::fill(labels.mutable_data(), labels.mutable_data() + labels.size(),
            static_cast<std::uint8_t>(ViewLabel::kNotSeen));
  for (py::ssize_t i = 0; i < f; ++i) {
    for (const HandDetection& hand : c.keypoints[i].hands) {
      const int side = hand.side == HandSide::kLeft ? 0 : 1;
      hand_scores.mutable_data()[2 * i + side] = hand.score;
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        const Keypoint2D& kp = hand.keypoints[k];
        if (kp.score <= 0.0) continue;
        const py::ssize_t at = (i * 2 + side) * 21 + k;
        scores.mutable_data()[at] = kp.score;
        pixels.mutable_data()[2 * at] = kp.pixel.x();
        pixels.mutable_data()[2 * at + 1] = kp.pixel.y();
      }
    }
    if (static_cast<std::size_t>(i) < c.labels.size()) {
      for (int side = 0; side < 2; ++side) {
        const std::string& l = c.labels[i][side];
        for (std::size_t k = 0; k < l.size() && k < 21; ++k) {
          labels.mutable_data()[(i * 2 + side) * 21 + k] = static_cast<std::uint8_t>(l[k]);
        }
      }
    }
  }
  py::dict d;
  d["name"] = name;
  py::array_t<std::int64_t> frames(f);
  Array t = NewArray({f});
  for (py::ssize_t i = 0; i < f; ++i) {
    frames.mutable_data()[i] = c.keypoints[i].frame;
    t.mutable_data()[i] = c.keypoints[i].t;
  }
  d["frames"] = frames;
  d["t"] = t;
  d["offset_s"] = c.offset_s;
  d["first_true_frame"] = c.first_true_frame;
  d["pixels"] = pixels;
  d["scores"] = scores;
  d["hand_scores"] = hand_scores;
  d["labels"] = labels;
  return Namespace(d);
}

}  // namespace

void BindSimHands(py::module_& m) {
  py::enum_<RigKind>(m, "RigKind").value("ring", RigKind::kRing).value("box", RigKind::kBox);
  using O = HandsMultiviewOptions;
  py::class_<O>(m, "HandsMultiviewOptions", "sim/hands_multiview_world.h's options (SI units).")
      .def(py::init<>())
      .def_readwrite("seed", &O::seed)
      .def_readwrite("rig", &O::rig, "'ring' (TACO-like) or 'box' (4 cameras)")
      .def_readwrite("num_cameras", &O::num_cameras, "ring only")
      .def_readwrite("ring_radius", &O::ring_radius, "metres, ring only")
      .def_readwrite("num_frames", &O::num_frames, "true capture instants")
      .def_readwrite("fps", &O::fps)
      .def_readwrite("wrist_speed", &O::wrist_speed, "m/s")
      .def_readwrite("noise_px", &O::noise_px, "Gaussian per image axis, pixels")
      .def_readwrite("missing_fraction", &O::missing_fraction)
      .def_readwrite("gross_fraction", &O::gross_fraction)
      .def_readwrite("gross_min_px", &O::gross_min_px)
      .def_readwrite("max_offset_s", &O::max_offset_s)
      .def_readwrite("jitter_s", &O::jitter_s)
      .def_readwrite("drop_fraction", &O::drop_fraction)
      .def_readwrite("max_late_start", &O::max_late_start)
      .def_readwrite("mesh_hands", &O::mesh_hands)
      .def_readwrite("held_object_radius", &O::held_object_radius, "metres; 0: none");

  m.def("hands_multiview_world", [](py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<HandsMultiviewOptions>(kwargs);
          HandsMultiviewWorld world;
          {
            py::gil_scoped_release release;
            world = MakeHandsMultiviewWorld(options);
          }
          const py::ssize_t t = static_cast<py::ssize_t>(world.truth.size());
          Array truth = NewArray({t, 2, 21, 3});
          for (py::ssize_t f = 0; f < t; ++f) {
            for (int side = 0; side < 2; ++side) {
              for (int k = 0; k < kNumHandKeypoints; ++k) {
                Eigen::Map<Eigen::Vector3d>(truth.mutable_data() + ((f * 2 + side) * 21 + k) * 3) =
                    world.truth[f][side][k];
              }
            }
          }
          py::list cameras;
          for (std::size_t c = 0; c < world.cameras.size(); ++c) {
            cameras.append(CaptureOf(world.rig.cameras[c].name, world.cameras[c]));
          }
          py::dict d;
          d["rig"] = world.rig;
          d["true_time"] = world.true_time;
          d["truth"] = truth;
          d["cameras"] = cameras;
          d["event_times"] = world.event_times;
          return Namespace(d);
        }, R"doc(
A synthetic multi-view hand capture with exact truth (sim/hands_multiview_world.h): a
ring of cameras around a table (TACO's 12) or the 4-camera box; a right and a left
hand grasping; per camera its own clock (offset, jitter, late start, drops) and a
detector-like keypoint stream (noise, missing points, scores, gross errors: displaced,
finger-swapped, hand-swapped). Rig frame: the table's centre, z up, metres; times in
seconds. Keywords: HandsMultiviewOptions (seed=1, rig='ring', num_cameras=12,
num_frames=300, noise_px=2, gross_fraction=0.2, ...). Returns a namespace: rig,
true_time (T,), truth (T, 2, 21, 3) (side 0 left, 1 right, hoikit keypoint order),
event_times {camera: s}, cameras: per camera name, frames (F,), t (F,), offset_s,
first_true_frame (camera frame f is true frame f + first_true_frame), pixels
(F, 2, 21, 2) NaN where not detected, scores (F, 2, 21), hand_scores (F, 2), labels
(F, 2, 21) bytes: '.' good, '-' not seen, 'd' displaced, 'f' finger swap, 'h' hand
swap.)doc");
}

}  // namespace hoikit::python
