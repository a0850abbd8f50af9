// The object metrics of `hoikit eval object` beyond the per-pose errors of metrics.cc:
// the test-set evaluation with BOP / YCB-Video conventions (metrics/object_eval.h:
// matching, ADD, ADD-S, ADD(-S)-0.1D, < 2 cm, per object and overall) and the
// YCB-Video toolbox's AUC (metrics/ycb_auc.h).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <span>
#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/metrics/object_eval.h"
#include "hoikit/metrics/pose_error.h"
#include "hoikit/metrics/ycb_auc.h"
#include "options.h"

namespace hoikit::python {
namespace {


// Records from ids (N, 3) [scene_id, image_id, object_id], rotations (N, 3, 3) and
// translations (N, 3) metres, scores (N,) or None. `finite`: refuse NaN (the ground
// truth); an estimate that is not finite is a failure the evaluation counts.
std::vector<PoseRecord> Records(py::handle ids, py::handle rotations, py::handle translations,
                                py::handle scores, const std::string& prefix, bool finite) {
  const std::string ids_name = prefix + "_ids", r_name = prefix + "_rotations",
                    t_name = prefix + "_translations", s_name = prefix + "_scores";
  IntArray id = IntArray::ensure(ids);
  if (!id || id.ndim() != 2 || id.shape(1) != 3) {
    PyErr_Clear();
    throw py::value_error(ids_name + ": expected integers of shape (N, 3) " +
                          "[scene_id, image_id, object_id]");
  }
  const py::ssize_t n = id.shape(0);
  Array r = AsArray(rotations, r_name.c_str(), {n, 3, 3}, "(N, 3, 3)");
  Array t = AsArray(translations, t_name.c_str(), {n, 3}, "(N, 3)");
  if (finite) {
    RequireFinite(r, r_name.c_str());
    RequireFinite(t, t_name.c_str());
  }
  Array s;
  if (!scores.is_none()) {
    s = AsArray(scores, s_name.c_str(), {n}, "(N,)");
    RequireFinite(s, s_name.c_str());
  }
  std::vector<PoseRecord> out(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    out[i].scene_id = id.data()[3 * i];
    out[i].image_id = id.data()[3 * i + 1];
    out[i].object_id = id.data()[3 * i + 2];
    out[i].score = scores.is_none() ? 1.0 : s.data()[i];
    out[i].pose.rotation =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data() + 9 * i);
    out[i].pose.translation = Eigen::Map<const Eigen::Vector3d>(t.data() + 3 * i);
  }
  return out;
}

// {object_id: points (M, 3)} or {object_id: (points, symmetric[, diameter])}.
std::map<int, ObjectModel> Models(const py::dict& models) {
  std::map<int, ObjectModel> out;
  for (auto item : models) {
    const int id = item.first.cast<int>();
    const std::string name = "models[" + std::to_string(id) + "]";
    ObjectModel model;
    py::handle points = item.second;
    if (py::isinstance<py::tuple>(item.second)) {
      const py::tuple entry = item.second.cast<py::tuple>();
      if (entry.size() < 2 || entry.size() > 3) {
        throw py::value_error(name + ": expected points or (points, symmetric[, diameter])");
      }
      points = entry[0];
      model.symmetric = entry[1].cast<bool>();
      if (entry.size() == 3) model.diameter = entry[2].cast<double>();
    }
    Array p = AsArray(points, name.c_str(), {-1, 3}, "(M, 3)");
    RequireFinite(p, name.c_str());
    if (p.shape(0) == 0) throw py::value_error(name + ": no points");
    model.points = ToColumns(p);
    out[id] = std::move(model);
  }
  return out;
}

py::object Instances(const std::vector<InstanceResult>& instances) {
  const py::ssize_t n = static_cast<py::ssize_t>(instances.size());
  py::array_t<int> ids({n, py::ssize_t{3}});
  py::array_t<bool> estimated(n);
  Array add = NewArray({n}), adds = NewArray({n}), re = NewArray({n}), te = NewArray({n});
  for (py::ssize_t i = 0; i < n; ++i) {
    const InstanceResult& r = instances[i];
    ids.mutable_data()[3 * i] = r.scene_id;
    ids.mutable_data()[3 * i + 1] = r.image_id;
    ids.mutable_data()[3 * i + 2] = r.object_id;
    estimated.mutable_data()[i] = r.estimated;
    add.mutable_data()[i] = r.add;
    adds.mutable_data()[i] = r.adds;
    re.mutable_data()[i] = r.rotation_error;
    te.mutable_data()[i] = r.translation_error;
  }
  py::dict out;
  out["ids"] = ids;
  out["estimated"] = estimated;
  out["add"] = add;
  out["adds"] = adds;
  out["rotation_error"] = re;
  out["translation_error"] = te;
  return Namespace(out);
}

}  // namespace

void BindObjectMetrics(py::module_& m) {
  py::class_<ObjectEvalOptions>(m, "ObjectEvalOptions")
      .def(py::init<>())
      .def_readwrite("auc_max_distance", &ObjectEvalOptions::auc_max_distance, "metres")
      .def_readwrite("below_threshold", &ObjectEvalOptions::below_threshold, "metres")
      .def_readwrite("diameter_fraction", &ObjectEvalOptions::diameter_fraction);
  using M = ObjectMetrics;
  py::class_<M>(m, "ObjectMetrics")
      .def_readonly("instances", &M::instances)
      .def_readonly("missing", &M::missing, "no finite estimate")
      .def_readonly("add_auc", &M::add_auc, "YCB-Video AUC of ADD, [0, 1]")
      .def_readonly("adds_auc", &M::adds_auc, "YCB-Video AUC of ADD-S, [0, 1]")
      .def_readonly("add_below_2cm", &M::add_below_2cm)
      .def_readonly("adds_below_2cm", &M::adds_below_2cm)
      .def_readonly("add_or_adds_01d", &M::add_or_adds_01d, "ADD(-S)-0.1D accuracy")
      .def_readonly("mean_rotation_error", &M::mean_rotation_error, "radians")
      .def_readonly("mean_translation_error", &M::mean_translation_error, "metres")
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "ObjectMetrics",
                      {"instances", "missing", "add_auc", "adds_auc", "add_or_adds_01d"});
      });

  m.def("evaluate_objects", [](py::handle gt_ids, py::handle gt_rotations,
                               py::handle gt_translations, py::handle est_ids,
                               py::handle est_rotations, py::handle est_translations,
                               py::handle est_scores, const py::dict& models,
                               py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<ObjectEvalOptions>(kwargs);
          const auto gt = Records(gt_ids, gt_rotations, gt_translations, py::none(), "gt", true);
          const auto est =
              Records(est_ids, est_rotations, est_translations, est_scores, "est", false);
          const auto model_map = Models(models);
          ObjectEvalSummary s;
          {
            py::gil_scoped_release release;
            s = EvaluateObjects(gt, est, model_map, options);
          }
          py::dict out;
          out["instances"] = Instances(s.instances);
          out["all"] = s.all;
          out["per_object"] = s.per_object;
          out["unknown_objects"] = s.unknown_objects;
          out["failures"] = s.failures;
          return Namespace(out);
        }, py::arg("gt_ids"), py::arg("gt_rotations"), py::arg("gt_translations"),
        py::arg("est_ids"), py::arg("est_rotations"), py::arg("est_translations"),
        py::arg("est_scores") = py::none(), py::arg("models") = py::dict(), R"doc(
`hoikit eval object`'s evaluation of a test set with BOP / YCB-Video conventions
(metrics/object_eval.h): every ground-truth instance gets the highest-scored
estimate(s) of its image and object (matched greedily by ADD-S) and its ADD, ADD-S,
rotation and translation errors; a missing or non-finite estimate is a failure with
infinite ADD / ADD-S, left out of the rotation / translation means.
ids (N, 3) integers [scene_id, image_id, object_id]; rotations (N, 3, 3) and
translations (N, 3) metres, x_in_cam = R x_in_model + t (BOP's cam_R_m2c, cam_t_m2c);
est_scores (M,) or None (all 1). The ground truth must be finite (ValueError).
models {object_id: points (P, 3) metres} or {object_id: (points, symmetric[,
diameter])}; symmetric objects use ADD-S in ADD(-S). Keywords: ObjectEvalOptions
(auc_max_distance=0.1 m, below_threshold=0.02 m, diameter_fraction=0.1). Returns a
namespace: instances (ids, estimated, add, adds, rotation_error, translation_error
arrays), all and per_object (ObjectMetrics), unknown_objects, failures. BadInputError
when the ground truth is empty or an object of it has no model.)doc");

  m.def("ycb_auc", [](py::handle distances, double max_distance) {
          Array d = AsArray(distances, "distances", {-1}, "(N,)");
          return YcbVideoAuc(std::span<const double>(d.data(), d.size()), max_distance);
        }, py::arg("distances"), py::arg("max_distance") = 0.1, R"doc(
The YCB-Video toolbox's area under the accuracy-threshold curve (VOCap) of ADD or
ADD-S distances (metres), in [0, 1]: distances above max_distance, infinite (missed)
and NaN ones are dropped from the curve but count in N; 0 when none is finite.)doc");
  m.def("fraction_below", [](py::handle distances, double threshold) {
          Array d = AsArray(distances, "distances", {-1}, "(N,)");
          return FractionBelow(std::span<const double>(d.data(), d.size()), threshold);
        }, py::arg("distances"), py::arg("threshold") = 0.02,
        "The fraction of all N distances strictly below threshold (metres; YCB-Video's < 2 cm).");
  m.def("translation_error", [](py::handle t_est, py::handle t_gt) {
          Array a = AsArray(t_est, "t_est", {3}, "(3,)");
          Array b = AsArray(t_gt, "t_gt", {3}, "(3,)");
          return TranslationError(Eigen::Map<const Eigen::Vector3d>(a.data()),
                                  Eigen::Map<const Eigen::Vector3d>(b.data()));
        }, py::arg("t_est"), py::arg("t_gt"), "BOP's te: |t_est - t_gt| (metres).");
  m.def("add_correct", &AddCorrect, py::arg("error"), py::arg("diameter"),
        py::arg("fraction") = 0.1,
        "ADD(-S)-0.1D: error < fraction * diameter (both metres).");
}

}  // namespace hoikit::python
