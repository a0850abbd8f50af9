// tracking/body_pose.h: a rigid body's pose from its markers seen by several cameras.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "markers.h"
#include "hoikit/tracking/body_pose.h"
#include "options.h"

namespace hoikit::python {

void BindBodyPose(py::module_& m) {
  py::class_<BodyView>(m, "BodyView", R"doc(
One camera's view of a rigid body: its intrinsics, the fixed cam_from_ref, and the
body's markers it detected: corners in the BODY frame (M, 4, 3) metres, their pixels
(M, 4, 2), ids (M,), the detector's corner sigmas (M, 4) pixels (0 = unknown).)doc")
      .def(py::init([](std::string camera, Camera intrinsics, Rigid3d cam_from_ref,
                       py::handle corners_in_body, py::handle corners_px, py::handle ids,
                       py::handle corner_sigma_px) {
             return BodyView{std::move(camera), std::move(intrinsics), cam_from_ref,
                             Markers(corners_in_body, corners_px, ids, corner_sigma_px)};
           }),
           py::arg("camera"), py::arg("intrinsics"), py::arg("cam_from_ref"),
           py::arg("corners_in_body"), py::arg("corners_px"), py::arg("ids") = py::none(),
           py::arg("corner_sigma_px") = py::none())
      .def_readonly("camera", &BodyView::camera)
      .def_property_readonly("num_markers", [](const BodyView& v) { return v.markers.size(); });
  using O = BodyPoseOptions;
  py::class_<O>(m, "BodyPoseOptions")
      .def(py::init<>())
      .def_readwrite("pnp", &O::pnp)
      .def_readwrite("corner_sigma_floor_px", &O::corner_sigma_floor_px)
      .def_readwrite("default_corner_sigma_px", &O::default_corner_sigma_px)
      .def_readwrite("huber_sigmas", &O::huber_sigmas)
      .def_readwrite("outlier_sigmas", &O::outlier_sigmas)
      .def_readwrite("outlier_px", &O::outlier_px)
      .def_readwrite("max_obliquity_deg", &O::max_obliquity_deg)
      .def_readwrite("refine_rounds", &O::refine_rounds)
      .def_readwrite("max_iterations", &O::max_iterations)
      .def_readwrite("per_camera_candidates", &O::per_camera_candidates);
  using R = BodyPoseResult;
  py::class_<R>(m, "BodyPoseResult")
      .def_readonly("ok", &R::ok)
      .def_readonly("failure", &R::failure)
      .def_readonly("ref_from_body", &R::ref_from_body)
      .def_readonly("num_cameras", &R::num_cameras)
      .def_readonly("num_markers", &R::num_markers)
      .def_readonly("num_outliers", &R::num_outliers)
      .def_readonly("rms_px", &R::rms_px)
      .def_readonly("mean_px", &R::mean_px)
      .def_readonly("inlier", &R::inlier)
      .def_readonly("iterations", &R::iterations)
      .def_readonly("covariance", &R::covariance,
                    "6x6 of (w radians, dt metres) perturbing ref_from_body")
      .def_readonly("variance_factor", &R::variance_factor)
      .def_property_readonly("rot_sigma_deg", &R::rot_sigma_deg)
      .def_property_readonly("trans_sigma_mm", &R::trans_sigma_mm)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "BodyPoseResult", {"ok", "failure", "ref_from_body", "num_cameras",
                                               "num_markers", "num_outliers", "rms_px"});
      });
  m.def("estimate_body_pose", [](const std::vector<BodyView>& views,
                                 const std::vector<Rigid3d>& guesses, py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<BodyPoseOptions>(kwargs, {{"pnp_", "pnp"}});
          py::gil_scoped_release release;
          return EstimateBodyPose(views, guesses, options);
        }, py::arg("views"), py::arg("guesses") = std::vector<Rigid3d>{}, R"doc(
A rigid body's pose ref_from_body from its markers seen by several cameras (seed 004
§5.2.2): every camera's marker PnP as candidates (plus `guesses`), scored on all
markers, the winner refined over every camera's inliers (whitened, Huber), with its
covariance. Keywords: BodyPoseOptions (MarkerPnpOptions with "pnp_").)doc");
}

}  // namespace hoikit::python
