// Conversions between numpy arrays and hoikit's Eigen types for the bindings.
//
// Inputs: any array-like is taken as float64 in C order; an array that already is one
// is used in place (no copy), anything else (float32, a Fortran-ordered or strided
// view, a list) is converted once. The shape is checked and a wrong one is a
// ValueError naming the argument and the shape expected ("points_in_cam: expected
// shape (N, 3), got (5, 2)"). Outputs are new numpy arrays that own their memory.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<int, py::array::c_style | py::array::forcecast>;

// `fields` as a types.SimpleNamespace (how the simulators return their worlds).
py::object Namespace(py::dict fields);

// `obj` as a float64 C-ordered array whose shape matches `shape`, where -1 is any
// size. `shape_text` is how the message spells it ("(N, 3)"). ValueError otherwise.
Array AsArray(py::handle obj, const char* name, std::initializer_list<py::ssize_t> shape,
              const char* shape_text);

// Refuses a NaN or infinity anywhere in `a` (ValueError naming `name` and the index).
void RequireFinite(const Array& a, const char* name);

// A new float64 array of the given shape.
Array NewArray(std::vector<py::ssize_t> shape);

// Row-major views of an (N, C) array.
template <int C>
using RowsMap = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, C, Eigen::RowMajor>>;
template <int C>
RowsMap<C> Rows(const Array& a) {
  return RowsMap<C>(a.data(), a.shape(0), C);
}

// (N, 3) <-> 3xN (the metrics and hand model keep points as columns).
Eigen::Matrix3Xd ToColumns(const Array& rows);
Array FromColumns(const Eigen::Matrix3Xd& points);

// A 4x4 or 3x4 [R | t] array as a rigid transform; the rotation must be orthonormal
// to 1e-6 (ValueError naming `name`).
Rigid3d ToRigid(py::handle obj, const char* name);
Rigid3d RigidFromRt(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, const char* name);

}  // namespace hoikit::python
