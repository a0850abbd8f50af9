// The rig and intrinsics files (io/calibration/rig_yaml.h, intrinsics_yaml.h), the
// Rig types (camera/rig.h) and the standard rigs (camera/camera_rigs.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <sstream>

#include "arrays.h"
#include "hoikit/camera/camera_rigs.h"
#include "hoikit/camera/rig.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit::python {
namespace {

std::string RigRepr(const Rig& rig) {
  std::ostringstream out;
  out << "Rig(cameras=[";
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    out << (i ? ", " : "") << "'" << rig.cameras[i].name << "'";
  }
  out << "])";
  return out.str();
}

}  // namespace

void BindCalibrationIo(py::module_& m) {
  py::class_<RigCamera>(m, "RigCamera", "One camera of a rig: name, intrinsics, pose.")
      .def(py::init([](std::string name, Camera camera, Rigid3d cam_from_rig) {
             return RigCamera{std::move(name), std::move(camera), cam_from_rig};
           }),
           py::arg("name"), py::arg("camera"), py::arg("cam_from_rig") = Rigid3d())
      .def_readwrite("name", &RigCamera::name)
      .def_readwrite("camera", &RigCamera::camera)
      .def_readwrite("cam_from_rig", &RigCamera::cam_from_rig,
                     "cam_from_box for an acquisition box (metres).")
      .def("__repr__", [](const RigCamera& c) {
        return "RigCamera(name='" + c.name + "', model='" +
               std::string(CameraModelName(c.camera.model)) + "')";
      });

  py::class_<Rig>(m, "Rig", R"doc(
Named cameras, each with intrinsics and its pose cam_from_rig (the rig frame is the
acquisition box's frame; for a board-calibrated rig it is the reference camera).)doc")
      .def(py::init([](std::vector<RigCamera> cameras) { return Rig{std::move(cameras)}; }),
           py::arg("cameras") = std::vector<RigCamera>{})
      .def_readwrite("cameras", &Rig::cameras, "In a stable, user-given order.")
      .def_property_readonly("names", &Rig::Names)
      .def("find", [](const Rig& rig, const std::string& name) -> py::object {
             const RigCamera* c = rig.Find(name);
             return c ? py::cast(*c) : py::none();
           }, py::arg("name"), "The camera called `name`, or None.")
      .def("__len__", [](const Rig& rig) { return rig.cameras.size(); })
      .def("__repr__", &RigRepr);

  m.def("ring_rig", [](int num_cameras, double radius_m, double low_height_m,
                       double high_height_m, Eigen::Vector3d target, int width, int height,
                       double focal_px, double k1, double k2) {
          RingRigOptions o;
          o.num_cameras = num_cameras;
          o.radius_m = radius_m;
          o.low_height_m = low_height_m;
          o.high_height_m = high_height_m;
          o.target = target;
          o.width = width;
          o.height = height;
          o.focal_px = focal_px;
          o.k1 = k1;
          o.k2 = k2;
          o.Check();
          return RingRig(o);
        },
        py::arg("num_cameras") = RingRigOptions{}.num_cameras,
        py::arg("radius_m") = RingRigOptions{}.radius_m,
        py::arg("low_height_m") = RingRigOptions{}.low_height_m,
        py::arg("high_height_m") = RingRigOptions{}.high_height_m,
        py::arg("target") = RingRigOptions{}.target, py::arg("width") = RingRigOptions{}.width,
        py::arg("height") = RingRigOptions{}.height,
        py::arg("focal_px") = RingRigOptions{}.focal_px, py::arg("k1") = RingRigOptions{}.k1,
        py::arg("k2") = RingRigOptions{}.k2, R"doc(
The ring of cameras around a table the multi-view simulators use: num_cameras at
radius_m from the z axis, alternately low_height_m and high_height_m high (metres),
all looking at `target`; OpenCV radial distortion k1, k2; names cam00, cam01, ...)doc");
  m.def("box_rig", &BoxRig, "The acquisition box's four cameras (seed 004).");

  m.def("read_intrinsics_yaml", [](const std::filesystem::path& path) {
          return ReadIntrinsicsYaml(path).camera;
        }, py::arg("path"), R"doc(
Reads and validates an intrinsics file (OpenCV FileStorage YAML with camera_matrix /
distortion_coefficients, as OpenCV's calibration sample writes). Errors name the file
and the key: BadInputError for a malformed or missing file, IoError when unreadable.)doc");
  m.def("write_intrinsics_yaml", [](const std::filesystem::path& path, const Camera& camera) {
          WriteIntrinsicsYaml(path, camera);
        }, py::arg("path"), py::arg("camera"),
        "Writes atomically, 17 significant digits (reading gives back the same bits).");
  m.def("read_rig_yaml", [](const std::filesystem::path& path) {
          RigFile file = ReadRigYaml(path);
          return py::make_tuple(file.rig, file.frame);
        }, py::arg("path"), R"doc(
Reads and validates a rig file: returns (rig, frame), frame "box" for an acquisition
box or "ref" for a board rig. Errors name the file and the key
("cameras.left.cam_from_box").)doc");
  m.def("write_rig_yaml", [](const std::filesystem::path& path, const Rig& rig,
                             const std::string& frame) {
          RigFile file;
          file.rig = rig;
          file.frame = frame;
          WriteRigYaml(path, file);
        }, py::arg("path"), py::arg("rig"), py::arg("frame") = "box",
        "Writes atomically; camera names must be unique identifiers.");
}

}  // namespace hoikit::python
