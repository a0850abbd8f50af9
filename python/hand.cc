// The hand mesh model (hand/mesh_model.h, mesh_skinning.h): MANO's structure, with
// MANO's own arrays or hoikit's licence-free stand-in; the forward pass (linear blend
// skinning) to vertices, MANO's 16 joints and hoikit's 21 keypoints.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "arrays.h"
#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/hand/standin_hand.h"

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

struct PyHandModel {
  std::shared_ptr<const HandMeshModel> model;
  HandPoseSpace space;
};

}  // namespace

void BindHand(py::module_& m) {
  py::class_<PyHandModel>(m, "HandModel", R"doc(
A hand mesh model with MANO's structure (template, joint regressor, skinning weights,
shape and pose blend shapes, PCA pose space). HandModel.stand_in() is hoikit's
licence-free stand-in (NOT MANO; docs/hand_model.md); MANO's own arrays come from the
user's MANO_RIGHT.pkl through `hoikit hand-model import`.)doc")
      .def_static("stand_in", [](const std::string& side, int pca_components,
                                 bool flat_hand_mean) {
             PyHandModel h{std::make_shared<const HandMeshModel>(StandInHandArrays(SideOf(side))),
                           HandPoseSpace{pca_components, flat_hand_mean}};
             h.space.Check(*h.model);
             return h;
           },
           py::arg("side") = "right", py::arg("pca_components") = 0,
           py::arg("flat_hand_mean") = false, R"doc(
The stand-in model for `side`. pca_components 0: the hand pose is 45 axis-angle values
(joints 1..15, radians); 1..C: that many PCA coefficients. flat_hand_mean: MANO's flag
(False adds the model's mean pose, a relaxed curled hand).)doc")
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
             return py::module_::import("types").attr("SimpleNamespace")(**out);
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
