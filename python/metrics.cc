// The metrics of `hoikit eval` (metrics/): the hand metrics with FreiHAND / HO-3D /
// DexYCB conventions (hand_eval.h, hand_alignment.h, point_errors.h) and BOP's object
// pose errors (pose_error.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/metrics/hand_alignment.h"
#include "hoikit/metrics/hand_eval.h"
#include "hoikit/metrics/pose_error.h"
#include "options.h"

namespace hoikit::python {
namespace {

// Frames from keypoints (F, 21, 3) and optional vertices (F, V, 3), metres.
std::vector<HandFrame> Frames(py::handle keypoints, py::handle vertices, const char* kname,
                              const char* vname) {
  Array k = AsArray(keypoints, kname, {-1, 21, 3}, "(F, 21, 3)");
  const py::ssize_t n = k.shape(0);
  const bool has_vertices = !vertices.is_none();
  Array v;
  if (has_vertices) v = AsArray(vertices, vname, {n, -1, 3}, "(F, V, 3)");
  std::vector<HandFrame> frames(n);
  for (py::ssize_t f = 0; f < n; ++f) {
    frames[f].keypoints = Eigen::Map<const Eigen::Matrix3Xd>(k.data() + f * 63, 3, 21);
    if (has_vertices) {
      const py::ssize_t nv = v.shape(1);
      frames[f].vertices = Eigen::Map<const Eigen::Matrix3Xd>(v.data() + f * nv * 3, 3, nv);
    }
  }
  return frames;
}

ObjectPose PoseOf(py::handle rotation, py::handle translation, const char* name) {
  Array r = AsArray(rotation, name, {3, 3}, "(3, 3)");
  Array t = AsArray(translation, name, {3}, "(3,)");
  ObjectPose pose;
  pose.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  pose.translation = Eigen::Map<const Eigen::Vector3d>(t.data());
  return pose;
}

void BindHandMetrics(py::module_& m) {
  py::enum_<PaConvention>(m, "PaConvention")
      .value("freihand_reflection_allowed", PaConvention::kReflectionAllowed)
      .value("proper_rotation", PaConvention::kProperRotation);
  py::class_<PaOptions>(m, "PaOptions")
      .def(py::init<>())
      .def_readwrite("convention", &PaOptions::convention)
      .def_readwrite("norm_epsilon", &PaOptions::norm_epsilon);
  py::class_<PckOptions>(m, "PckOptions")
      .def(py::init<>())
      .def_readwrite("min_threshold", &PckOptions::min_threshold, "metres")
      .def_readwrite("max_threshold", &PckOptions::max_threshold, "metres")
      .def_readwrite("steps", &PckOptions::steps);
  py::class_<HandEvalOptions>(m, "HandEvalOptions")
      .def(py::init<>())
      .def_readwrite("pa", &HandEvalOptions::pa)
      .def_readwrite("pck", &HandEvalOptions::pck)
      .def_readwrite("fscore_thresholds", &HandEvalOptions::fscore_thresholds)
      .def_readwrite("root", &HandEvalOptions::root)
      .def_readwrite("bone_end", &HandEvalOptions::bone_end)
      .def_readwrite("fps", &HandEvalOptions::fps);
  py::class_<PointErrorSummary>(m, "PointErrorSummary")
      .def_readonly("num_frames", &PointErrorSummary::num_frames)
      .def_readonly("mean", &PointErrorSummary::mean, "metres")
      .def_readonly("auc", &PointErrorSummary::auc)
      .def_readonly("thresholds", &PointErrorSummary::thresholds, "metres")
      .def_readonly("pck", &PointErrorSummary::pck)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "PointErrorSummary", {"num_frames", "mean", "auc"});
      });
  py::class_<AccelErrorSummary>(m, "AccelErrorSummary")
      .def_readonly("mean", &AccelErrorSummary::mean)
      .def_readonly("count", &AccelErrorSummary::count)
      .def_readonly("per_frame", &AccelErrorSummary::per_frame);
  using S = HandEvalSummary;
  py::class_<S>(m, "HandEvalSummary")
      .def_readonly("num_frames", &S::num_frames)
      .def_readonly("num_evaluated", &S::num_evaluated)
      .def_readonly("failed_frames", &S::failed_frames)
      .def_readonly("pa_convention", &S::pa_convention)
      .def_readonly("keypoints", &S::keypoints, "absolute MPJPE")
      .def_readonly("keypoints_root_relative", &S::keypoints_root_relative)
      .def_readonly("keypoints_pa", &S::keypoints_pa, "after align_w_scale (PA-MPJPE)")
      .def_readonly("keypoints_scale_translation", &S::keypoints_scale_translation,
                    "after HO-3D's align_sc_tr")
      .def_readonly("has_vertices", &S::has_vertices)
      .def_readonly("vertices_aligned_on_their_own", &S::vertices_aligned_on_their_own)
      .def_readonly("vertices", &S::vertices)
      .def_readonly("vertices_pa", &S::vertices_pa)
      .def_readonly("fscore_thresholds", &S::fscore_thresholds)
      .def_readonly("fscore", &S::fscore)
      .def_readonly("fscore_unaligned", &S::fscore_unaligned)
      .def_readonly("accel_per_frame2", &S::accel_per_frame2)
      .def_readonly("accel_per_s2", &S::accel_per_s2)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "HandEvalSummary",
                      {"num_frames", "num_evaluated", "keypoints", "keypoints_pa",
                       "vertices", "vertices_pa", "fscore"});
      });

  m.def("evaluate_hands", [](py::handle gt_keypoints, py::handle pred_keypoints,
                             py::handle gt_vertices, py::handle pred_vertices,
                             py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<HandEvalOptions>(
              kwargs, {{"pa_", "pa"}, {"pck_", "pck"}});
          const auto gt = Frames(gt_keypoints, gt_vertices, "gt_keypoints", "gt_vertices");
          const auto pred =
              Frames(pred_keypoints, pred_vertices, "pred_keypoints", "pred_vertices");
          py::gil_scoped_release release;
          return EvaluateHands(gt, pred, options);
        }, py::arg("gt_keypoints"), py::arg("pred_keypoints"),
        py::arg("gt_vertices") = py::none(), py::arg("pred_vertices") = py::none(), R"doc(
Every hand metric of `hoikit eval hand` in one pass: MPJPE (absolute, root-relative,
Procrustes-aligned as FreiHAND's align_w_scale, HO-3D's scale-translation), MPVPE and
PA-MPVPE, PCK/AUC of each (0..50 mm, 100 steps), F-scores at 5 and 15 mm before and
after alignment, acceleration errors when fps > 0. Keypoints (F, 21, 3) in hoikit
order, vertices (F, V, 3), metres. A frame whose prediction is not finite is a failure
(listed, left out of every average). Keywords: HandEvalOptions (fscore_thresholds,
root=0, bone_end=9, fps=0), PaOptions with "pa_" (pa_convention, pa_norm_epsilon=1e-8),
PckOptions with "pck_".)doc");
  m.def("align_pa", [](py::handle gt, py::handle pred, PaConvention convention,
                       double norm_epsilon) {
          Array g = AsArray(gt, "gt", {-1, 3}, "(N, 3)");
          Array p = AsArray(pred, "pred", {g.shape(0), 3}, "(N, 3)");
          PaOptions options;
          options.convention = convention;
          options.norm_epsilon = norm_epsilon;
          options.Check();
          return FromColumns(AlignPa(ToColumns(g), ToColumns(p), options));
        }, py::arg("gt"), py::arg("pred"),
        py::arg("convention") = PaConvention::kReflectionAllowed,
        py::arg("norm_epsilon") = PaOptions{}.norm_epsilon,
        "FreiHAND's align_w_scale(gt, pred): pred (N, 3) aligned onto gt by a similarity.");
  m.def("align_scale_translation", [](py::handle gt, py::handle pred, int root, int bone_end) {
          Array g = AsArray(gt, "gt", {21, 3}, "(21, 3)");
          Array p = AsArray(pred, "pred", {21, 3}, "(21, 3)");
          return FromColumns(AlignScaleTranslation(ToColumns(g), ToColumns(p), root, bone_end));
        }, py::arg("gt"), py::arg("pred"), py::arg("root") = 0, py::arg("bone_end") = 9,
        "HO-3D's align_sc_tr: scale by the root-bone_end bone, then move the root onto gt's.");
}

void BindPoseErrors(py::module_& m) {
  m.def("add_error", [](py::handle r_est, py::handle t_est, py::handle r_gt, py::handle t_gt,
                        py::handle points) {
          Array p = AsArray(points, "points_in_model", {-1, 3}, "(N, 3)");
          return AddError(PoseOf(r_est, t_est, "est"), PoseOf(r_gt, t_gt, "gt"), ToColumns(p));
        }, py::arg("r_est"), py::arg("t_est"), py::arg("r_gt"), py::arg("t_gt"),
        py::arg("points_in_model"),
        "BOP's ADD: the mean distance between the model points under the two poses (metres).");
  m.def("adds_error", [](py::handle r_est, py::handle t_est, py::handle r_gt, py::handle t_gt,
                         py::handle points) {
          Array p = AsArray(points, "points_in_model", {-1, 3}, "(N, 3)");
          const ObjectModelPoints model(ToColumns(p));
          return AddSError(PoseOf(r_est, t_est, "est"), PoseOf(r_gt, t_gt, "gt"), model);
        }, py::arg("r_est"), py::arg("t_est"), py::arg("r_gt"), py::arg("t_gt"),
        py::arg("points_in_model"),
        "BOP's ADD-S (adi): mean distance to the nearest estimate-posed point (metres).");
  m.def("rotation_error", [](py::handle r_est, py::handle r_gt) {
          Array a = AsArray(r_est, "r_est", {3, 3}, "(3, 3)");
          Array b = AsArray(r_gt, "r_gt", {3, 3}, "(3, 3)");
          using M = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
          return RotationErrorRad(M(a.data()), M(b.data()));
        }, py::arg("r_est"), py::arg("r_gt"),
        "BOP's re: arccos((tr(R_est R_gt^-1) - 1) / 2), radians, clamped.");
  m.def("model_diameter", [](py::handle points) {
          Array p = AsArray(points, "points", {-1, 3}, "(N, 3)");
          return ModelDiameter(ToColumns(p));
        }, py::arg("points"), "The largest distance between two points (BOP's diameter).");
}

}  // namespace

void BindMetrics(py::module_& m) {
  BindHandMetrics(m);
  BindPoseErrors(m);
}

}  // namespace hoikit::python
