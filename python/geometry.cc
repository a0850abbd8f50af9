// geometry/rigid3.h: Rigid3 (target_from_source, metres) and point transforms.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <sstream>

#include "arrays.h"
#include "hoikit/geometry/rigid3.h"

namespace hoikit::python {

std::string RigidRepr(const Rigid3d& t) {
  std::ostringstream out;
  const Eigen::Quaterniond& q = t.rotation;
  out.precision(6);
  out << "Rigid3(quaternion_wxyz=[" << q.w() << ", " << q.x() << ", " << q.y() << ", "
      << q.z() << "], translation=[" << t.translation.x() << ", " << t.translation.y()
      << ", " << t.translation.z() << "])";
  return out.str();
}

void BindGeometry(py::module_& m) {
  py::class_<Rigid3d>(m, "Rigid3", R"doc(
A rigid transform target_from_source: x_in_target = R @ x_in_source + t (metres).
Name variables for the frames they map between (cam_from_box), so that compositions
read left to right: cam_from_object = cam_from_box * box_from_object.)doc")
      .def(py::init<>(), "The identity.")
      .def(py::init([](py::handle rotation, py::handle translation) {
             Array r = AsArray(rotation, "rotation", {3, 3}, "(3, 3)");
             Array t = AsArray(translation, "translation", {3}, "(3,)");
             RequireFinite(r, "rotation");
             RequireFinite(t, "translation");
             return RigidFromRt(
                 Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data()),
                 Eigen::Map<const Eigen::Vector3d>(t.data()), "rotation");
           }),
           py::arg("rotation"), py::arg("translation"),
           "From a 3x3 rotation matrix and a translation (metres).")
      .def_static("from_matrix", [](py::handle m) { return ToRigid(m, "matrix"); },
                  py::arg("matrix"),
                  "From a 4x4 [R t; 0 1] or 3x4 [R | t] matrix (metres).")
      .def_property_readonly("matrix", &Rigid3d::ToMatrix4, "The 4x4 matrix [R t; 0 1].")
      .def_property_readonly("rotation_matrix", &Rigid3d::RotationMatrix, "R, 3x3.")
      .def_property_readonly("translation", [](const Rigid3d& t) { return t.translation; },
                             "t, metres.")
      .def_property_readonly("quaternion_wxyz", [](const Rigid3d& t) {
             return Eigen::Vector4d(t.rotation.w(), t.rotation.x(), t.rotation.y(),
                                    t.rotation.z());
           }, "The unit quaternion (w, x, y, z).")
      .def("inverse", &Rigid3d::Inverse, "source_from_target.")
      .def("__mul__", [](const Rigid3d& a, const Rigid3d& b) { return a * b; },
           "a_from_b * b_from_c = a_from_c.")
      .def("transform", [](const Rigid3d& t, py::handle points) {
             Array p = AsArray(points, "points", {-1, 3}, "(N, 3)");
             Array out = NewArray({p.shape(0), 3});
             Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> o(
                 out.mutable_data(), p.shape(0), 3);
             const Eigen::Matrix3d r = t.RotationMatrix();
             o = (Rows<3>(p) * r.transpose()).rowwise() + t.translation.transpose();
             return out;
           }, py::arg("points"),
           "x_in_target for every row of an (N, 3) array x_in_source (metres).")
      .def("__repr__", &RigidRepr);
}

}  // namespace hoikit::python
