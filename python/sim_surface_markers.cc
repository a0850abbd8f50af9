// The object-registration world of seed 003 C.1 (sim/surface_markers_world.h) as
// arrays: the object mesh, the marker centres in the object frame (noiseless) and in
// the tracked body's frame (noisy), and the true object_from_body, what `hoikit
// simulate object-markers` writes as object.ply, markers.csv and truth.yaml.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "hoikit/sim/surface_markers_world.h"
#include "options.h"

namespace hoikit::python {
namespace {

// vertices (V, 3) metres, faces (F, 3) int32 vertex indices.
py::tuple MeshArrays(const TriangleMesh& mesh) {
  const py::ssize_t f = mesh.faces.cols();
  py::array_t<std::int32_t> faces({f, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < f; ++i) {
    for (int k = 0; k < 3; ++k) faces.mutable_data()[i * 3 + k] = mesh.faces(k, i);
  }
  return py::make_tuple(FromColumns(mesh.vertices), faces);
}

}  // namespace

void BindSimSurfaceMarkers(py::module_& m) {
  using O = SurfaceMarkersWorldOptions;
  py::class_<O>(m, "SurfaceMarkersWorldOptions",
                "sim/surface_markers_world.h's options (metres).")
      .def(py::init<>())
      .def_readwrite("shape", &O::shape, "blob | tool | box")
      .def_readwrite("markers", &O::markers, "seed 003 C.1: 4 tracked + 10 more")
      .def_readwrite("noise", &O::noise, "metres, Gaussian per axis in the body frame")
      .def_readwrite("marker_radius", &O::marker_radius, "metres, out along the face normal")
      .def_readwrite("seed", &O::seed);
  m.def("object_shape_names", &ObjectShapeNames, "The shapes of surface_markers_world.");
  m.def("object_shape_mesh", [](const std::string& shape) { return MeshArrays(ObjectShapeMesh(shape)); },
        py::arg("shape"), R"doc(
The mesh of a named shape (object_shape_names()): (vertices (V, 3) metres in the object
frame, centred on the origin; faces (F, 3) int32). UsageError for an unknown name.)doc");
  m.def("surface_markers_world", [](py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<SurfaceMarkersWorldOptions>(kwargs);
          SurfaceMarkersWorld world;
          {
            py::gil_scoped_release release;
            world = MakeSurfaceMarkersWorld(options);
          }
          const py::tuple mesh = MeshArrays(world.mesh);
          py::dict d;
          d["vertices"] = mesh[0];
          d["faces"] = mesh[1];
          d["object_from_body"] = world.object_from_body;
          d["in_object"] = FromColumns(world.in_object);
          d["in_body"] = FromColumns(world.in_body);
          return Namespace(d);
        }, R"doc(
The object-registration world (seed 003 C.1, sim/surface_markers_world.h): an object
mesh, markers stuck at random points of its surface (area-weighted), their centres
marker_radius out along the face normal, seen in a tracked rigid body's frame with
Gaussian noise. Shapes (metres, object frame centred on the origin): blob (irregular
10 x 6 x 4 cm), tool (20 x 5 x 3.6 cm), box (rounded 8 x 5 x 3 cm, symmetric under the
three half-turns: four poses fit equally). Keywords: SurfaceMarkersWorldOptions
(shape='blob', markers=14, noise=0.0005 m, marker_radius=0.004 m, seed=1). Returns a
namespace: vertices (V, 3), faces (F, 3) int32, object_from_body (Rigid3, the truth),
in_object (M, 3) noiseless marker centres, in_body (M, 3) with noise; metres.)doc");
}

}  // namespace hoikit::python
