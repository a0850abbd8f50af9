// The monocular hand-ranging world of seed 000 (sim/hands_mono.h) as arrays: the phone
// camera and its pose, per subject its size and Algorithm 1's calibration sequence,
// the test frames at known distances and the fit frames, each as detected keypoints
// with their exact truth, what `hoikit simulate hands-mono` writes to a session folder.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>

#include "arrays.h"
#include "hoikit/geometry/rotation.h"
#include "hoikit/sim/hands_mono.h"
#include "options.h"

namespace hoikit::python {
namespace {

template <typename T>
py::array_t<T> NewOf(py::ssize_t n) {
  return py::array_t<T>(n);
}

// Frames as arrays (F = number of frames; one hand per frame, NaN where none).
py::object FramesOf(const std::vector<HandsMonoFrame>& frames) {
  const py::ssize_t f = static_cast<py::ssize_t>(frames.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Array pixels = NewArray({f, 21, 2}), scores = NewArray({f, 21}), world = NewArray({f, 21, 3});
  Array hand_score = NewArray({f}), distance = NewArray({f}), palm = NewArray({f, 3});
  Array keypoints_in_cam = NewArray({f, 21, 3}), noise_px = NewArray({f});
  Array keypoint_noise_px = NewArray({f, 21}), world_noise_m = NewArray({f, 21});
  Array palm_tilt = NewArray({f}), t = NewArray({f});
  auto frame_index = NewOf<std::int64_t>(f);
  auto subject = NewOf<std::int32_t>(f), distance_cm = NewOf<std::int32_t>(f);
  auto outdoor = NewOf<bool>(f), occluded = NewOf<bool>(f), complex = NewOf<bool>(f);
  auto right = NewOf<bool>(f);
  py::list sequence, pose, occluded_keypoints;
  for (Array* a : {&pixels, &scores, &world, &hand_score}) {
    std::fill(a->mutable_data(), a->mutable_data() + a->size(), nan);
  }
  for (py::ssize_t i = 0; i < f; ++i) {
    const HandsMonoFrame& fr = frames[i];
    const HandsMonoTruth& tr = fr.truth;
    frame_index.mutable_data()[i] = fr.keypoints.frame;
    t.mutable_data()[i] = fr.keypoints.t;
    right.mutable_data()[i] = true;
    if (!fr.keypoints.hands.empty()) {
      const HandDetection& hand = fr.keypoints.hands.front();
      right.mutable_data()[i] = hand.side == HandSide::kRight;
      hand_score.mutable_data()[i] = hand.score;
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        Eigen::Map<Eigen::Vector2d>(pixels.mutable_data() + (i * 21 + k) * 2) =
            hand.keypoints[k].pixel;
        scores.mutable_data()[i * 21 + k] = hand.keypoints[k].score;
        if (hand.world) {
          Eigen::Map<Eigen::Vector3d>(world.mutable_data() + (i * 21 + k) * 3) = (*hand.world)[k];
        }
      }
    }
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      Eigen::Map<Eigen::Vector3d>(keypoints_in_cam.mutable_data() + (i * 21 + k) * 3) =
          tr.keypoints_in_cam[k];
      keypoint_noise_px.mutable_data()[i * 21 + k] = tr.keypoint_noise_px[k];
      world_noise_m.mutable_data()[i * 21 + k] = tr.world_noise_m[k];
    }
    Eigen::Map<Eigen::Vector3d>(palm.mutable_data() + i * 3) = tr.palm_in_cam;
    distance.mutable_data()[i] = tr.distance;
    noise_px.mutable_data()[i] = tr.noise_px;
    palm_tilt.mutable_data()[i] = tr.palm_tilt;
    subject.mutable_data()[i] = tr.subject;
    distance_cm.mutable_data()[i] = tr.condition.distance_cm;
    outdoor.mutable_data()[i] = tr.condition.environment == Environment::kOutdoor;
    occluded.mutable_data()[i] = tr.condition.occluded;
    complex.mutable_data()[i] = tr.complex;
    sequence.append(tr.sequence);
    pose.append(tr.pose);
    occluded_keypoints.append(py::cast(tr.occluded));
  }
  py::dict d;
  d["frame"] = frame_index;
  d["t"] = t;
  d["right"] = right;
  d["hand_score"] = hand_score;
  d["pixels"] = pixels;
  d["scores"] = scores;
  d["world_landmarks"] = world;
  d["sequence"] = sequence;
  d["subject"] = subject;
  d["distance_cm"] = distance_cm;
  d["outdoor"] = outdoor;
  d["occluded"] = occluded;
  d["pose"] = pose;
  d["complex"] = complex;
  d["distance"] = distance;
  d["palm_in_cam"] = palm;
  d["keypoints_in_cam"] = keypoints_in_cam;
  d["noise_px"] = noise_px;
  d["occluded_keypoints"] = occluded_keypoints;
  d["keypoint_noise_px"] = keypoint_noise_px;
  d["world_noise_m"] = world_noise_m;
  d["palm_tilt"] = palm_tilt;
  return Namespace(d);
}

}  // namespace

void BindSimHandsMono(py::module_& m) {
  py::class_<EulerIntrinsicZYX>(m, "EulerIntrinsicZYX",
                                "Intrinsic z-y-x angles (geometry/rotation.h), radians.")
      .def(py::init<>())
      .def_readwrite("yaw", &EulerIntrinsicZYX::yaw, "radians, about z, applied first")
      .def_readwrite("pitch", &EulerIntrinsicZYX::pitch, "radians, about the new y")
      .def_readwrite("roll", &EulerIntrinsicZYX::roll, "radians, about the newest x, last");
  using D = DetectorModel;
  py::class_<D>(m, "DetectorModel", "sim/hands_mono_detector.h's MediaPipe-like detector.")
      .def(py::init<>())
      .def_readwrite("sigma_px", &D::sigma_px, "image-space noise floor, pixels")
      .def_readwrite("sigma_crop_px", &D::sigma_crop_px, "landmark network jitter, crop px")
      .def_readwrite("crop_size", &D::crop_size, "crop side after resampling, crop pixels")
      .def_readwrite("crop_scale", &D::crop_scale, "crop side / palm size")
      .def_readwrite("finger_factor", &D::finger_factor)
      .def_readwrite("bias_px", &D::bias_px, "contraction from the image's blur, pixels")
      .def_readwrite("bias_rel", &D::bias_rel, "contraction relative to the centroid offset")
      .def_readwrite("world_sigma", &D::world_sigma, "metres")
      .def_readwrite("min_score", &D::min_score)
      .def_readwrite("max_score", &D::max_score);
  using O = HandsMonoOptions;
  py::class_<O>(m, "HandsMonoOptions", "sim/hands_mono.h's options (SI units).")
      .def(py::init<>())
      .def_readwrite("seed", &O::seed)
      .def_readwrite("subjects", &O::subjects, "test subjects, each with a calibration")
      .def_readwrite("frames_per_sequence", &O::frames_per_sequence,
                     "per subject x distance x environment x occlusion")
      .def_readwrite("distances_cm", &O::distances_cm, "true test distances, cm")
      .def_readwrite("size_spread", &O::size_spread, "hand size uniform in 1 +- spread")
      .def_readwrite("bone_jitter", &O::bone_jitter, "relative per-bone variation")
      .def_readwrite("complex_fraction", &O::complex_fraction)
      .def_readwrite("fit_subjects", &O::fit_subjects)
      .def_readwrite("fit_frames", &O::fit_frames)
      .def_readwrite("fit_min_distance", &O::fit_min_distance, "metres")
      .def_readwrite("fit_max_distance", &O::fit_max_distance, "metres")
      .def_readwrite("calibration_frames", &O::calibration_frames)
      .def_readwrite("calibration_distance", &O::calibration_distance, "metres, lens to palm")
      .def_readwrite("fps", &O::fps)
      .def_readwrite("width", &O::width, "pixels")
      .def_readwrite("height", &O::height, "pixels")
      .def_readwrite("focal", &O::focal, "pixels")
      .def_readwrite("k1", &O::k1)
      .def_readwrite("k2", &O::k2)
      .def_readwrite("device", &O::device, "world_from_cam, intrinsic z-y-x, radians")
      .def_readwrite("camera_height", &O::camera_height, "metres above the floor")
      .def_readwrite("indoor", &O::indoor, "also the calibration and fit frames")
      .def_readwrite("outdoor", &O::outdoor);

  m.def("hands_mono_world", [](py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<HandsMonoOptions>(
              kwargs, {{"device_", "device"}, {"indoor_", "indoor"}, {"outdoor_", "outdoor"}});
          HandsMonoSession s;
          {
            py::gil_scoped_release release;
            s = SimulateHandsMono(options);
          }
          py::list subjects;
          for (const HandsMonoSubject& subject : s.subjects) {
            py::dict d;
            d["id"] = subject.id;
            d["side"] = subject.side == HandSide::kLeft ? "left" : "right";
            d["size"] = subject.size;
            d["calibration"] = FramesOf(subject.calibration);
            subjects.append(Namespace(d));
          }
          Array world_from_cam = NewArray({3, 3});
          Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(world_from_cam.mutable_data()) =
              RotationFromEuler(s.device);
          py::dict d;
          d["seed"] = s.seed;
          d["camera"] = s.camera;
          d["device"] = s.device;
          d["world_from_cam"] = world_from_cam;
          d["camera_height"] = s.camera_height;
          d["calibration_distance"] = s.calibration_distance;
          d["distances_cm"] = s.distances_cm;
          d["frames_per_sequence"] = s.frames_per_sequence;
          d["subjects"] = subjects;
          d["test"] = FramesOf(s.test);
          d["fit"] = FramesOf(s.fit);
          return Namespace(d);
        }, R"doc(
The monocular hand-ranging world of seed 000 (sim/hands_mono.h): a phone-like camera
with a known pose, subjects whose hands differ in size, and sequences of 2D keypoints
as a MediaPipe-like detector would report them, with exact truth. test: per subject,
true distance (palm centre to lens, exactly distances_cm), environment (indoor,
outdoor) and occlusion, a sequence in which the hand moves, turns and articulates, the
last complex_fraction in a complex pose (tilted palm, fist, pointing); subjects[k].
calibration: Algorithm 1's frontal sequence at calibration_distance; fit: other
subjects at 15-110 cm for the SNN. Camera frame: x right, y down, z forward, metres.
Keywords: HandsMonoOptions (seed=0, subjects=4, frames_per_sequence=20, distances_cm=
[20..100], fit_frames=600, calibration_frames=90, ...); device_yaw/pitch/roll and
indoor_/outdoor_ + a DetectorModel field set the nested ones. Returns a namespace:
seed, camera, device, world_from_cam (3, 3), camera_height, calibration_distance,
distances_cm, frames_per_sequence, subjects [id, side, size, calibration], test, fit;
each frame set has per frame (F): frame, t, right, hand_score, pixels (F, 21, 2) as
detected (distorted), scores (F, 21), world_landmarks (F, 21, 3), sequence, subject,
distance_cm, outdoor, occluded, pose, complex, distance (m), palm_in_cam (F, 3),
keypoints_in_cam (F, 21, 3), noise_px, occluded_keypoints, keypoint_noise_px (F, 21)
(0: a gross guess), world_noise_m (F, 21), palm_tilt (rad).)doc");
}

}  // namespace hoikit::python
