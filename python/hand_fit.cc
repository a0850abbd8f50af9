// The multi-view hand fit (handfit/hand_fit.h, seed 003 C.3): a hand mesh model fitted
// to one hand's 2D keypoints in every camera of a rig and its triangulated keypoints
// over a sequence, what `hoikit hands fit` runs per hand.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "arrays.h"
#include "hand_model.h"
#include "hoikit/camera/rig.h"
#include "hoikit/handfit/hand_fit.h"
#include "options.h"

namespace hoikit::python {
namespace {

std::vector<FitCamera> FitCameras(const Rig& rig) {
  std::vector<FitCamera> out;
  for (const RigCamera& c : rig.cameras) {
    FitCamera f;
    f.rotation = c.cam_from_rig.RotationMatrix();
    f.translation = c.cam_from_rig.translation;
    f.fx = c.camera.params[0];
    f.fy = c.camera.params[1];
    out.push_back(f);
  }
  return out;
}

// pixels (F, V, 21, 2) as detected (NaN: not seen), scores (F, V, 21) or None (1 where
// seen), valid (F, V, 21) the triangulation's mask or None (all seen ones),
// keypoints3d (F, 21, 3) metres in the rig frame (NaN: none).
std::vector<HandFitFrame> FitFrames(const Rig& rig, py::handle pixels, py::handle scores,
                                    py::handle valid, py::handle keypoints3d) {
  const py::ssize_t v = static_cast<py::ssize_t>(rig.cameras.size());
  Array px = AsArray(pixels, "pixels", {-1, v, 21, 2}, "(F, V, 21, 2) with V the rig's cameras");
  const py::ssize_t n = px.shape(0);
  Array k3 = AsArray(keypoints3d, "keypoints3d", {n, 21, 3}, "(F, 21, 3)");
  Array sc;
  if (!scores.is_none()) {
    sc = AsArray(scores, "scores", {n, v, 21}, "(F, V, 21)");
    RequireFinite(sc, "scores");
  }
  py::array_t<bool, py::array::c_style | py::array::forcecast> mask;
  if (!valid.is_none()) {
    mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(valid);
    if (!mask || mask.ndim() != 3 || mask.shape(0) != n || mask.shape(1) != v || mask.shape(2) != 21) {
      PyErr_Clear();
      throw py::value_error("valid: expected booleans of shape (F, V, 21)");
    }
  }
  std::vector<HandFitFrame> frames(n);
  for (py::ssize_t f = 0; f < n; ++f) {
    for (py::ssize_t c = 0; c < v; ++c) {
      for (int k = 0; k < 21; ++k) {
        const py::ssize_t at = (f * v + c) * 21 + k;
        const double* u = px.data() + 2 * at;
        const double score = scores.is_none() ? 1.0 : sc.data()[at];
        if (!std::isfinite(u[0]) || !std::isfinite(u[1]) || score <= 0.0) continue;
        const auto normalised = rig.cameras[c].camera.CamFromImg(Eigen::Vector2d(u[0], u[1]));
        if (!normalised) continue;
        FitObservation o;
        o.camera = static_cast<int>(c);
        o.keypoint = k;
        o.normalised = *normalised;
        o.score = std::min(score, 1.0);
        o.valid = valid.is_none() || mask.data()[at];
        frames[f].observations.push_back(o);
      }
    }
    for (int k = 0; k < 21; ++k) {
      const double* x = k3.data() + (f * 21 + k) * 3;
      if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])) {
        frames[f].keypoints3d[k] = Eigen::Vector3d(x[0], x[1], x[2]);
      }
    }
  }
  return frames;
}

}  // namespace

void BindHandFit(py::module_& m) {
  using O = HandFitOptions;
  py::class_<O>(m, "HandFitOptions", "handfit/hand_fit.h's options (SI units, pixels).")
      .def(py::init<>())
      .def_readwrite("use_2d", &O::use_2d)
      .def_readwrite("sigma_2d_px", &O::sigma_2d_px)
      .def_readwrite("cauchy_2d", &O::cauchy_2d)
      .def_readwrite("use_3d", &O::use_3d)
      .def_readwrite("sigma_3d_m", &O::sigma_3d_m)
      .def_readwrite("cauchy_3d", &O::cauchy_3d)
      .def_readwrite("remask_sigmas", &O::remask_sigmas)
      .def_readwrite("use_angle_limits", &O::use_angle_limits)
      .def_readwrite("angle_sigma_rad", &O::angle_sigma_rad)
      .def_readwrite("use_temporal", &O::use_temporal)
      .def_readwrite("translation_step_sigma_m", &O::translation_step_sigma_m)
      .def_readwrite("pose_acceleration_sigma", &O::pose_acceleration_sigma)
      .def_readwrite("rotation_acceleration_sigma_rad", &O::rotation_acceleration_sigma_rad)
      .def_readwrite("shape_sigma", &O::shape_sigma)
      .def_readwrite("estimate_shape", &O::estimate_shape)
      .def_readwrite("fixed_shape", &O::fixed_shape)
      .def_readwrite("joint", &O::joint)
      .def_readwrite("max_iterations_frame", &O::max_iterations_frame)
      .def_readwrite("max_iterations_joint", &O::max_iterations_joint)
      .def_readwrite("min_keypoints", &O::min_keypoints)
      .def_readwrite("threads", &O::threads);

  m.def("fit_hand", [](const PyHandModel& model, const Rig& rig, py::handle pixels,
                       py::handle keypoints3d, py::handle scores, py::handle valid,
                       py::kwargs kwargs) {
          HandFitOptions options = OptionsFromKwargs<HandFitOptions>(kwargs);
          options.space = model.space;
          options.Check();
          const std::vector<HandFitFrame> frames = FitFrames(rig, pixels, scores, valid, keypoints3d);
          HandFit fit;
          {
            py::gil_scoped_release release;
            fit = FitHandSequence(*model.model, FitCameras(rig), frames, options);
          }
          const py::ssize_t n = static_cast<py::ssize_t>(frames.size());
          const py::ssize_t p = model.space.hand_pose_size();
          py::array_t<bool> fitted(n);
          Array rotation = NewArray({n, 3}), pose = NewArray({n, p}), translation = NewArray({n, 3});
          Array keypoints = NewArray({n, 21, 3}), reprojection = NewArray({n}), error3d = NewArray({n});
          for (Array* a : {&rotation, &pose, &translation, &keypoints, &reprojection, &error3d}) {
            std::fill(a->mutable_data(), a->mutable_data() + a->size(), 0.0);
          }
          for (py::ssize_t f = 0; f < n; ++f) {
            const auto& r = fit.frames[f];
            fitted.mutable_data()[f] = r.has_value();
            if (!r) continue;
            Eigen::Map<Eigen::Vector3d>(rotation.mutable_data() + 3 * f) = r->global_rotation;
            Eigen::Map<Eigen::VectorXd>(pose.mutable_data() + p * f, p) = r->hand_pose;
            Eigen::Map<Eigen::Vector3d>(translation.mutable_data() + 3 * f) = r->translation;
            for (int k = 0; k < 21; ++k) {
              Eigen::Map<Eigen::Vector3d>(keypoints.mutable_data() + (f * 21 + k) * 3) = r->keypoints[k];
            }
            reprojection.mutable_data()[f] = r->reprojection_px;
            error3d.mutable_data()[f] = r->keypoint3d_m;
          }
          py::dict d;
          d["shape"] = fit.shape;
          d["fitted"] = fitted;
          d["global_rotation"] = rotation;
          d["hand_pose"] = pose;
          d["translation"] = translation;
          d["keypoints"] = keypoints;
          d["reprojection_px"] = reprojection;
          d["keypoint3d_m"] = error3d;
          d["frames"] = fit.summary.frames;
          d["skipped"] = fit.summary.skipped;
          d["iterations"] = fit.summary.iterations;
          d["seconds"] = fit.summary.seconds;
          return Namespace(d);
        }, py::arg("model"), py::arg("rig"), py::arg("pixels"), py::arg("keypoints3d"),
        py::arg("scores") = py::none(), py::arg("valid") = py::none(), R"doc(
Fits `model` (its pose space: axis-angles or PCA) to one hand over consecutive frames
(handfit/hand_fit.h, seed 003 C.3, Eq. 4-11 without an object): the 2D keypoints of
every camera (Cauchy-robust, score-weighted), the triangulated keypoints, the joint
angle limits, the temporal terms and a shape prior; per frame warm-started, then the
validity mask drawn again from the model and a joint pass with the shape free.
pixels (F, V, 21, 2) as detected (NaN: not seen), keypoints3d (F, 21, 3) rig frame,
metres (NaN: not triangulated), scores (F, V, 21), valid (F, V, 21) the triangulation's
mask (triangulate_robust's `valid`). Keywords: HandFitOptions (sigma_2d_px=2,
sigma_3d_m=0.005, estimate_shape=True, min_keypoints=6, ...). The model needs 10 shape
directions. Returns shape (10,), fitted (F,), global_rotation (F, 3), hand_pose (F, P),
translation (F, 3), keypoints (F, 21, 3) rig frame, reprojection_px, keypoint3d_m
(zeros where not fitted), frames, skipped, iterations, seconds.)doc");
}

}  // namespace hoikit::python
