// One camera's pose from square markers: robust marker PnP (markers/marker_pnp.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/markers/marker_pnp.h"
#include "markers.h"
#include "options.h"

namespace hoikit::python {

// Markers from corners (M, 4, 3) in the world (or body) frame and (M, 4, 2) pixels, ArUco
// corner order; ids (M,) default 0..M-1; sigmas (M, 4) pixels, default 0 (unknown).
std::vector<MarkerCorrespondence> Markers(py::handle corners_3d, py::handle corners_px,
                                          py::handle ids, py::handle sigmas) {
  Array world = AsArray(corners_3d, "corners_in_world", {-1, 4, 3}, "(M, 4, 3)");
  const py::ssize_t n = world.shape(0);
  Array px = AsArray(corners_px, "corners_px", {n, 4, 2}, "(M, 4, 2)");
  RequireFinite(world, "corners_in_world");
  RequireFinite(px, "corners_px");
  std::vector<int> id_list;
  if (!ids.is_none()) {
    id_list = ids.cast<std::vector<int>>();
    if (static_cast<py::ssize_t>(id_list.size()) != n) {
      throw py::value_error("ids: expected one id per marker (" + std::to_string(n) + ")");
    }
  }
  const bool has_sigmas = !sigmas.is_none();
  Array sigma;
  if (has_sigmas) {
    sigma = AsArray(sigmas, "corner_sigma_px", {n, 4}, "(M, 4)");
    RequireFinite(sigma, "corner_sigma_px");
  }
  std::vector<MarkerCorrespondence> markers(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    markers[i].id = id_list.empty() ? static_cast<int>(i) : id_list[i];
    for (int k = 0; k < 4; ++k) {
      markers[i].corners_in_world[k] = Eigen::Map<const Eigen::Vector3d>(world.data() + (4 * i + k) * 3);
      markers[i].corners_px[k] = Eigen::Map<const Eigen::Vector2d>(px.data() + (4 * i + k) * 2);
      if (has_sigmas) markers[i].corner_sigma_px[k] = sigma.data()[4 * i + k];
    }
  }
  return markers;
}

namespace {

void BindMarkerPnp(py::module_& m) {
  py::class_<MarkerPnpOptions>(m, "MarkerPnpOptions")
      .def(py::init<>())
      .def_readwrite("inlier_threshold_px", &MarkerPnpOptions::inlier_threshold_px)
      .def_readwrite("max_hypotheses", &MarkerPnpOptions::max_hypotheses);
  py::class_<MarkerPnpResult>(m, "MarkerPnpResult")
      .def_readonly("ok", &MarkerPnpResult::ok)
      .def_readonly("cam_from_world", &MarkerPnpResult::cam_from_world)
      .def_readonly("inlier", &MarkerPnpResult::inlier)
      .def_readonly("num_inliers", &MarkerPnpResult::num_inliers)
      .def_readonly("rms_px", &MarkerPnpResult::rms_px)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "MarkerPnpResult", {"ok", "cam_from_world", "num_inliers", "rms_px"});
      });
  m.def("estimate_pose_from_markers", [](const Camera& camera, py::handle corners_in_world,
                                         py::handle corners_px, py::handle ids,
                                         py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<MarkerPnpOptions>(kwargs);
          const auto markers = Markers(corners_in_world, corners_px, ids, py::none());
          py::gil_scoped_release release;
          return EstimatePoseFromMarkers(camera, markers, options);
        }, py::arg("camera"), py::arg("corners_in_world"), py::arg("corners_px"),
        py::arg("ids") = py::none(), R"doc(
A camera's pose cam_from_world from square markers with known corners (M, 4, 3)
(metres) detected at corners_px (M, 4, 2), both in ArUco corner order: one IPPE
hypothesis per marker, scored on every marker (MSAC), the best refined on its
inliers, so a flipped or misplaced marker cannot win. Keywords: MarkerPnpOptions
(inlier_threshold_px=3, max_hypotheses=200).)doc");
}

}  // namespace

void BindMarkers(py::module_& m) {
  BindMarkerPnp(m);
}

}  // namespace hoikit::python
