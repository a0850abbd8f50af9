// Seed 000's models 2-4 (ranging/triangle_ranging.h): the SNN fitted on frames with
// known distances (FitPaperRanging), fused with the similar-triangle (model2) or the
// camera-pose ranging (model3), and model3 with the subject's palm from Algorithm 1
// (CalibratePalm, ranging/virtual_hand.h) and the virtual-hand compensation (model4).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.h"
#include "hand_detections.h"
#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/triangle_ranging.h"
#include "hoikit/ranging/virtual_hand.h"

namespace hoikit::python {
namespace {

std::vector<PalmObservation> Observe(const Camera& camera, const std::vector<HandDetection>& d,
                                     double min_keypoint_score) {
  ObservationOptions options;
  options.min_keypoint_score = min_keypoint_score;
  options.Check();
  std::vector<PalmObservation> out;
  for (const HandDetection& h : d) out.push_back(ObservePalm(h, camera, options));
  return out;
}

}  // namespace

void BindRangingPaper(py::module_& m) {
  py::class_<PalmCalibration>(m, "PalmCalibration",
                              "Algorithm 1's subject palm (ranging/virtual_hand.h).")
      .def_property_readonly("triangle", [](const PalmCalibration& c) {
          return py::make_tuple(c.triangle.sigma, c.triangle.mu, c.triangle.eta);
        }, "(sigma |5-17|, mu |0-17|, eta |0-5|), metres")
      .def_readonly("distance", &PalmCalibration::distance, "metres")
      .def_readonly("frames", &PalmCalibration::frames)
      .def("__repr__", [](const PalmCalibration& c) {
        return "PalmCalibration(sigma=" + std::to_string(c.triangle.sigma) +
               ", mu=" + std::to_string(c.triangle.mu) + ", eta=" + std::to_string(c.triangle.eta) +
               ", frames=" + std::to_string(c.frames) + ")";
      });

  using P = PaperRangingParams;
  py::class_<P>(m, "PaperRanging", R"doc(
Seed 000's fitted models (triangle_ranging.h's PaperRangingParams): the SNN (palm
size in pixels -> distance, a polynomial of cross-validated degree), the relative RMS
errors of each path on the fit data (the fusion's inverse-variance weights), the
camera angles and, for model4, the subject's palm.)doc")
      .def_property_readonly("snn_degree", [](const P& p) { return p.snn ? p.snn->degree : 0; })
      .def_property_readonly("snn_cv_rmse", [](const P& p) { return p.snn ? p.snn->cv_rmse : 0.0; },
                             "held-out RMSE of the SNN, metres")
      .def_property_readonly("snn_domain_px", [](const P& p) {
          return p.snn ? py::make_tuple(p.snn->x_min, p.snn->x_max) : py::make_tuple(0.0, 0.0);
        }, "the palm sizes (pixels) the SNN was fitted on")
      .def_readwrite("snn_rel_sigma", &P::snn_rel_sigma)
      .def_readwrite("triangle_rel_sigma", &P::triangle_rel_sigma)
      .def_readwrite("camera_pose_rel_sigma", &P::camera_pose_rel_sigma)
      .def_readwrite("confidence_exponent", &P::confidence_exponent)
      .def_readwrite("subject", &P::subject, "PalmCalibration for model4, or None");

  m.def("fit_paper_ranging", [](const Camera& camera, py::handle keypoints_px,
                                py::handle distances, py::handle scores, const std::string& side,
                                double alpha, double beta, double min_keypoint_score) {
          const auto detections = HandDetections(keypoints_px, scores, side);
          Array d = AsArray(distances, "distances", {static_cast<py::ssize_t>(detections.size())},
                            "(F,) as keypoints_px's frames");
          RequireFinite(d, "distances");
          const auto obs = Observe(camera, detections, min_keypoint_score);
          py::gil_scoped_release release;
          return FitPaperRanging(obs, std::vector<double>(d.data(), d.data() + d.size()),
                                 CameraAngles{alpha, beta}, AveragePalmTriangle());
        }, py::arg("camera"), py::arg("keypoints_px"), py::arg("distances"),
        py::arg("scores") = py::none(), py::arg("side") = "right", py::arg("alpha") = 0.0,
        py::arg("beta") = 0.0,
        py::arg("min_keypoint_score") = ObservationOptions{}.min_keypoint_score, R"doc(
Fits seed 000's SNN on frames of one hand with known distances (metres, palm to lens):
keypoints_px (F, 21, 2) as detected, distances (F,), scores (F, 21) (default 1); the
camera angles alpha, beta (radians) of the device. Frames without the palm triangle
(keypoints 0, 5, 17) are skipped; BadInputError when too few remain.)doc");

  m.def("calibrate_palm", [](const Camera& camera, py::handle keypoints_px, double distance,
                             py::handle scores, const std::string& side) {
          if (!(distance > 0.0)) throw py::value_error("distance: expected > 0 metres");
          const auto detections = HandDetections(keypoints_px, scores, side);
          py::gil_scoped_release release;
          return CalibratePalm(detections, camera, distance);
        }, py::arg("camera"), py::arg("keypoints_px"), py::arg("distance"),
        py::arg("scores") = py::none(), py::arg("side") = "right", R"doc(
Algorithm 1 of seed 000: the subject's palm from a sequence with the frontal palm at a
known distance (metres, lens to palm plane along the optical axis); keypoints_px
(F, 21, 2), scores (F, 21). BadInputError when no frame qualifies.)doc");

  m.def("range_paper_model", [](const Camera& camera, py::handle keypoints_px,
                                const PaperRangingParams& ranging, int model, py::handle scores,
                                const std::string& side, double min_keypoint_score) {
          if (model < 1 || model > 4) throw py::value_error("model: expected 1, 2, 3 or 4");
          const auto obs = Observe(camera, HandDetections(keypoints_px, scores, side),
                                   min_keypoint_score);
          const py::ssize_t n = static_cast<py::ssize_t>(obs.size());
          Array distance = NewArray({n}), shallow = NewArray({n}), deep = NewArray({n});
          py::array_t<std::int8_t> status(n);
          py::array_t<bool> refused(n);
          {
            py::gil_scoped_release release;
            for (py::ssize_t f = 0; f < n; ++f) {
              const PaperRange r = RangePaperModel(static_cast<PaperModel>(model), obs[f], ranging);
              distance.mutable_data()[f] = r.distance;
              shallow.mutable_data()[f] = r.shallow;
              deep.mutable_data()[f] = r.deep;
              status.mutable_data()[f] = static_cast<std::int8_t>(r.status);
              refused.mutable_data()[f] = r.snn_refused;
            }
          }
          py::dict out;
          out["distance"] = distance;
          out["shallow"] = shallow;
          out["deep"] = deep;
          out["status"] = status;
          out["ok"] = status.attr("__eq__")(0);
          out["snn_refused"] = refused;
          return Namespace(out);
        }, py::arg("camera"), py::arg("keypoints_px"), py::arg("ranging"), py::arg("model"),
        py::arg("scores") = py::none(), py::arg("side") = "right",
        py::arg("min_keypoint_score") = ObservationOptions{}.min_keypoint_score, R"doc(
Seed 000's model 1-4 on one hand per frame (keypoints_px (F, 21, 2), scores (F, 21))
with a fitted PaperRanging: model2 fuses the SNN with the similar triangles, model3
with the camera-pose ranging, model4 is model3 with ranging.subject's palm and the
virtual-hand compensation (status no_calibration without a subject). Returns
distance (F,) metres (0 where none), shallow (the SNN's), deep (the geometry's),
status (range_status_names), ok, snn_refused (outside the SNN's fitted range: the
geometry alone).)doc");
}

}  // namespace hoikit::python
