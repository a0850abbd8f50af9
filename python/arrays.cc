#include "arrays.h"

#include <cmath>
#include <sstream>

namespace hoikit::python {
namespace {

std::string ShapeOf(const py::array& a) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out << (i ? ", " : "") << a.shape(i);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

}  // namespace

Array AsArray(py::handle obj, const char* name, std::initializer_list<py::ssize_t> shape,
              const char* shape_text) {
  Array a = Array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + ": expected an array of numbers of shape " +
                         shape_text);
  }
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  py::ssize_t i = 0;
  for (py::ssize_t expected : shape) {
    if (!ok) break;
    ok = expected < 0 || a.shape(i) == expected;
    ++i;
  }
  if (!ok) {
    throw py::value_error(std::string(name) + ": expected shape " + shape_text + ", got " +
                          ShapeOf(a));
  }
  return a;
}

void RequireFinite(const Array& a, const char* name) {
  const double* data = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(data[i])) {
      throw py::value_error(std::string(name) + ": not finite at flat index " +
                            std::to_string(i) + " (NaN or infinity)");
    }
  }
}

Array NewArray(std::vector<py::ssize_t> shape) { return Array(shape); }

Eigen::Matrix3Xd ToColumns(const Array& rows) { return Rows<3>(rows).transpose(); }

Array FromColumns(const Eigen::Matrix3Xd& points) {
  Array out = NewArray({points.cols(), 3});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      out.mutable_data(), points.cols(), 3) = points.transpose();
  return out;
}

Rigid3d ToRigid(py::handle obj, const char* name) {
  Array a = Array::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != 4 || (a.shape(0) != 3 && a.shape(0) != 4)) {
    PyErr_Clear();
    throw py::value_error(std::string(name) + ": expected a 4x4 or 3x4 [R | t] matrix");
  }
  RequireFinite(a, name);
  Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> m(a.data());
  return RigidFromRt(m.leftCols<3>(), m.col(3), name);
}

Rigid3d RigidFromRt(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, const char* name) {
  if (!(r.transpose() * r - Eigen::Matrix3d::Identity()).isZero(1e-6) ||
      r.determinant() < 0) {
    throw py::value_error(std::string(name) + ": the 3x3 block is not a rotation " +
                          "(orthonormal with determinant +1, to 1e-6)");
  }
  return Rigid3d(r, t);
}

py::object Namespace(py::dict fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

}  // namespace hoikit::python
