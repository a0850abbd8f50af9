// The hand mesh model (hand/mesh_model.h, mesh_skinning.h): MANO's structure, with
// MANO's own arrays or hoikit's licence-free stand-in; the forward pass (linear blend
// skinning) to vertices, MANO's 16 joints and hoikit's 21 keypoints.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "arrays.h"
#include "hand_model.h"
#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/io/hands/hand_mesh_file.h"

namespace hoikit::python {
namespace {

HandSide SideOf(const std::string& side) {
  if (side == "right") return HandSide::kRight;
  if (side == "left") return HandSide::kLeft;
  throw py::value_error("side: expected 'right' or 'left', got '" + side + "'");
}

// Values of an optional (n,) argument, or an empty vector for None.
Eigen::VectorXd Vector(py::handle obj, const char* name) {
  if (obj.is_none()) return {};
  Array a = AsArray(obj, name, {-1}, "(n,)");
  RequireFinite(a, name);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

Eigen::Vector3d Vector3(py::handle obj, const char* name) {
  Array a = AsArray(obj, name, {3}, "(3,)");
  RequireFinite(a, name);
  return Eigen::Map<const Eigen::Vector3d>(a.data());
}

PyHandModel Checked(HandMeshArrays arrays, int pca_components, bool flat_hand_mean) {
  PyHandModel h{std::make_shared<const HandMeshModel>(std::move(arrays)),
                HandPoseSpace{pca_components, flat_hand_mean}};
  h.space.Check(*h.model);
  return h;
}

using RowsD = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// A float64 array of `dims` as a row-major (rows, cols) matrix, named as MANO names it.
RowMatrixXd Matrix(const py::dict& a, const char* name, std::initializer_list<py::ssize_t> dims,
                   const char* text, py::ssize_t rows) {
  if (!a.contains(name)) throw py::value_error(std::string(name) + ": missing");
  Array x = AsArray(a[name], name, dims, text);
  return RowsD(x.data(), rows, x.size() / std::max<py::ssize_t>(rows, 1));
}

IntArray Ints(const py::dict& a, const char* name, std::initializer_list<py::ssize_t> dims) {
  if (!a.contains(name)) throw py::value_error(std::string(name) + ": missing");
  IntArray x = IntArray::ensure(a[name]);
  bool ok = x && x.ndim() == static_cast<py::ssize_t>(dims.size());
  py::ssize_t i = 0;
  for (py::ssize_t d : dims) {
    ok = ok && (d < 0 || x.shape(i) == d);
    ++i;
  }
  if (!ok) {
    PyErr_Clear();
    throw py::value_error(std::string(name) + ": expected integers of MANO's shape");
  }
  return x;
}

// MANO's arrays by their pickle names (hand_mesh_file.h lists them and their shapes).
HandMeshArrays ArraysFromDict(const py::dict& a, const std::string& side, bool mano) {
  HandMeshArrays out;
  out.side = SideOf(side);
  out.origin = mano ? HandMeshOrigin::kMano : HandMeshOrigin::kStandIn;
  out.description = "from Python arrays";
  if (!a.contains("v_template")) throw py::value_error("v_template: missing");
  const py::ssize_t nv = AsArray(a["v_template"], "v_template", {-1, 3}, "(V, 3)").shape(0);
  out.template_vertices = Matrix(a, "v_template", {nv, 3}, "(V, 3)", nv).transpose();
  const IntArray f = Ints(a, "faces", {-1, 3});
  out.faces = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
                  f.data(), f.shape(0), 3).transpose();
  out.joint_regressor = Matrix(a, "J_regressor", {kMeshJoints, nv}, "(16, V)", kMeshJoints);
  out.skinning_weights = Matrix(a, "weights", {nv, kMeshJoints}, "(V, 16)", nv).transpose();
  out.shape_dirs = Matrix(a, "shapedirs", {nv, 3, -1}, "(V, 3, S)", 3 * nv);
  // Held as float32, as .hkm files and smplx hold them (docs/hand_model.md).
  out.pose_dirs = Matrix(a, "posedirs", {nv, 3, 135}, "(V, 3, 135)", 3 * nv).cast<float>();
  if (!a.contains("hands_components")) throw py::value_error("hands_components: missing");
  const py::ssize_t nc =
      AsArray(a["hands_components"], "hands_components", {-1, 45}, "(C, 45)").shape(0);
  out.pca_components = Matrix(a, "hands_components", {nc, 45}, "(C, 45)", nc);
  out.pca_mean = Matrix(a, "hands_mean", {45}, "(45,)", 45);
  if (a.contains("parents")) {
    const IntArray p = Ints(a, "parents", {kMeshJoints});
    std::copy(p.data(), p.data() + kMeshJoints, out.parents.begin());
  }
  const IntArray t = Ints(a, "tip_vertices", {kMeshTips});
  std::copy(t.data(), t.data() + kMeshTips, out.tip_vertices.begin());
  return out;
}

py::dict ArraysToDict(const HandMeshArrays& a) {
  const py::ssize_t nv = a.num_vertices();
  auto rows = [](const RowMatrixXd& m, std::vector<py::ssize_t> shape) {
    Array out = NewArray(shape);
    std::copy(m.data(), m.data() + m.size(), out.mutable_data());
    return out;
  };
  py::dict d;
  d["v_template"] = FromColumns(a.template_vertices);
  d["faces"] = Eigen::Matrix<int, Eigen::Dynamic, 3>(a.faces.transpose());
  d["J_regressor"] = rows(a.joint_regressor, {kMeshJoints, nv});
  d["weights"] = rows(a.skinning_weights.transpose(), {nv, kMeshJoints});
  d["shapedirs"] = rows(a.shape_dirs, {nv, 3, a.num_shape()});
  d["posedirs"] = rows(a.pose_dirs.cast<double>(), {nv, 3, 135});
  d["hands_components"] = rows(a.pca_components, {a.num_pca_components(), 45});
  d["hands_mean"] = rows(a.pca_mean.transpose(), {45});
  d["parents"] = std::vector<int>(a.parents.begin(), a.parents.end());
  d["tip_vertices"] = std::vector<int>(a.tip_vertices.begin(), a.tip_vertices.end());
  return d;
}

}  // namespace

void BindHand(py::module_& m) {
  py::class_<PyHandModel>(m, "HandModel", R"doc(
A hand mesh model with MANO's structure (template, joint regressor, skinning weights,
shape and pose blend shapes, PCA pose space). HandModel.stand_in() is hoikit's
licence-free stand-in (NOT MANO; docs/hand_model.md); MANO's own arrays come from the
user's MANO_RIGHT.pkl through `hoikit hand-model import`.)doc")
      .def_static("stand_in", [](const std::string& side, int pca_components,
                                 bool flat_hand_mean) {
             return Checked(StandInHandArrays(SideOf(side)), pca_components, flat_hand_mean);
           },
           py::arg("side") = "right", py::arg("pca_components") = 0,
           py::arg("flat_hand_mean") = false, R"doc(
The stand-in model for `side`. pca_components 0: the hand pose is 45 axis-angle values
(joints 1..15, radians); 1..C: that many PCA coefficients. flat_hand_mean: MANO's flag
(False adds the model's mean pose, a relaxed curled hand).)doc")
      .def_static("load", [](const std::string& path, int pca_components, bool flat_hand_mean) {
             return Checked(ReadHandMeshFile(path), pca_components, flat_hand_mean);
           }, py::arg("path"), py::arg("pca_components") = 0, py::arg("flat_hand_mean") = false,
           "A model from a .hkm file (io/hands/hand_mesh_file.h; `hoikit hand-model import` "
           "makes one from MANO's pickle). BadInputError naming the file and the array.")
      .def_static("from_arrays", [](const py::dict& arrays, const std::string& side, bool mano,
                                    int pca_components, bool flat_hand_mean) {
             return Checked(ArraysFromDict(arrays, side, mano), pca_components, flat_hand_mean);
           }, py::arg("arrays"), py::arg("side") = "right", py::arg("mano") = true,
           py::arg("pca_components") = 0, py::arg("flat_hand_mean") = false, R"doc(
A model from MANO's arrays by their pickle names (v_template (V, 3), faces (F, 3),
J_regressor (16, V) dense, weights (V, 16), shapedirs (V, 3, S), posedirs (V, 3, 135),
hands_components (C, 45), hands_mean (45,), tip_vertices (5,), parents (16,)
optional), e.g. from a MANO pickle the user loaded; posedirs is held rounded to float32
(as .hkm files hold it). mano=True marks them MANO's
(MANO's licence applies). A missing or misshapen array is ValueError; arrays that do
not fit MANO's structure are BadInputError naming the array.)doc")
      .def("arrays", [](const PyHandModel& h) { return ArraysToDict(h.model->arrays()); },
           "The model's arrays by MANO's names (from_arrays' input).")
      .def("save", [](const PyHandModel& h, const std::string& path) {
             WriteHandMeshFile(path, h.model->arrays());
           }, py::arg("path"), "Writes the model as a .hkm file (atomically).")
      .def_property_readonly("num_vertices", [](const PyHandModel& h) { return h.model->num_vertices(); })
      .def_property_readonly("num_shape", [](const PyHandModel& h) { return h.model->num_shape(); })
      .def_property_readonly("hand_pose_size", [](const PyHandModel& h) { return h.space.hand_pose_size(); })
      .def_property_readonly("faces", [](const PyHandModel& h) {
             return Eigen::Matrix<int, Eigen::Dynamic, 3>(h.model->arrays().faces.transpose());
           }, "(F, 3) vertex ids")
      .def_property_readonly("template_vertices", [](const PyHandModel& h) {
             return FromColumns(h.model->arrays().template_vertices);
           }, "(V, 3) metres, the model frame")
      .def("forward", [](const PyHandModel& h, py::handle global_rotation, py::handle hand_pose,
                         py::handle shape, py::handle translation) {
             HandMeshParameters p;
             p.global_rotation = Vector3(global_rotation, "global_rotation");
             p.hand_pose = Vector(hand_pose, "hand_pose");
             p.shape = Vector(shape, "shape");
             p.translation = Vector3(translation, "translation");
             PosedHandMesh posed;
             {
               py::gil_scoped_release release;
               posed = PoseHandMesh(*h.model, h.space, p);
             }
             Array keypoints = NewArray({kNumHandKeypoints, 3});
             for (int k = 0; k < kNumHandKeypoints; ++k) {
               Eigen::Map<Eigen::Vector3d>(keypoints.mutable_data() + 3 * k) = posed.keypoints[k];
             }
             Array joints = NewArray({kMeshJoints, 3});
             for (int j = 0; j < kMeshJoints; ++j) {
               Eigen::Map<Eigen::Vector3d>(joints.mutable_data() + 3 * j) = posed.joints[j];
             }
             py::dict out;
             out["vertices"] = FromColumns(posed.vertices);
             out["keypoints"] = keypoints;
             out["joints"] = joints;
             return Namespace(out);
           },
           py::arg("global_rotation") = Eigen::Vector3d(0.0, 0.0, 0.0), py::arg("hand_pose") = py::none(),
           py::arg("shape") = py::none(), py::arg("translation") = Eigen::Vector3d(0.0, 0.0, 0.0), R"doc(
The forward pass (linear blend skinning): global_rotation (3,) angle-axis radians,
hand_pose (hand_pose_size,) (None = zeros), shape (num_shape,) betas (None = zeros),
translation (3,) metres. Returns vertices (V, 3), keypoints (21, 3) in hoikit's order
and joints (16, 3) in MANO's, metres in the model frame. A wrong count of values is
hoikit.UsageError.)doc")
      .def("__repr__", [](const PyHandModel& h) {
        return "HandModel(" + h.model->arrays().description + ", vertices=" +
               std::to_string(h.model->num_vertices()) + ", shape=" +
               std::to_string(h.model->num_shape()) + ")";
      });
}

}  // namespace hoikit::python
