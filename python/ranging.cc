// The ranging models (ranging/): a hand's distance from one camera's 2D keypoints,
// by hoikit's palm PnP (palm_pnp_ranging.h) or seed 000's similar triangles
// (triangle_ranging.h model1, triangle_geometry.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "hand_detections.h"
#include "hoikit/ranging/observation.h"
#include "hoikit/ranging/palm_pnp_ranging.h"
#include "hoikit/ranging/triangle_geometry.h"
#include "hoikit/ranging/triangle_ranging.h"
#include "options.h"

namespace hoikit::python {

void BindRanging(py::module_& m) {
  py::class_<PalmPoseOptions>(m, "PalmPoseOptions")
      .def(py::init<>())
      .def_readwrite("robust_scale_px", &PalmPoseOptions::robust_scale_px)
      .def_readwrite("robust_scale_rel", &PalmPoseOptions::robust_scale_rel)
      .def_readwrite("outlier_factor", &PalmPoseOptions::outlier_factor)
      .def_readwrite("full_weight_score", &PalmPoseOptions::full_weight_score)
      .def_readwrite("zero_weight_score", &PalmPoseOptions::zero_weight_score)
      .def_readwrite("max_iterations", &PalmPoseOptions::max_iterations)
      .def_readwrite("leave_one_out", &PalmPoseOptions::leave_one_out)
      .def_readwrite("ambiguity_ratio", &PalmPoseOptions::ambiguity_ratio)
      .def_readwrite("world_prior", &PalmPoseOptions::world_prior)
      .def_readwrite("world_sigma_floor_m", &PalmPoseOptions::world_sigma_floor_m);
  py::class_<ObservationOptions>(m, "ObservationOptions")
      .def(py::init<>())
      .def_readwrite("min_keypoint_score", &ObservationOptions::min_keypoint_score)
      .def_readwrite("fingers", &ObservationOptions::fingers);

  m.def("range_hands", [](const Camera& camera, py::handle keypoints_px, py::handle scores,
                          const std::string& side, const std::string& model, double alpha,
                          double beta, double min_keypoint_score, py::kwargs kwargs) {
          const auto pose_options = OptionsFromKwargs<PalmPoseOptions>(kwargs);
          ObservationOptions observation_options;
          observation_options.min_keypoint_score = min_keypoint_score;
          observation_options.Check();
          if (model != "hoikit" && model != "model1") {
            throw py::value_error("model: expected 'hoikit' or 'model1', got '" + model + "'");
          }
          const std::vector<HandDetection> detections = HandDetections(keypoints_px, scores, side);
          const py::ssize_t frames = static_cast<py::ssize_t>(detections.size());
          PaperRangingParams paper;
          paper.population = AveragePalmTriangle();
          paper.angles = CameraAngles{alpha, beta};
          Array distance = NewArray({frames});
          Array palm = NewArray({frames, 3});
          py::array_t<std::int8_t> status(frames);
          {
            py::gil_scoped_release release;
            for (py::ssize_t f = 0; f < frames; ++f) {
              const PalmObservation obs = ObservePalm(detections[f], camera, observation_options);
              if (model == "hoikit") {
                const HoikitRange r = RangeHoikit(obs, nullptr, pose_options);
                distance.mutable_data()[f] = r.distance;
                Eigen::Map<Eigen::Vector3d>(palm.mutable_data() + 3 * f) = r.palm_in_cam;
                status.mutable_data()[f] = static_cast<std::int8_t>(r.status);
              } else {
                const PaperRange r = RangePaperModel(PaperModel::kModel1, obs, paper);
                distance.mutable_data()[f] = r.distance;
                Eigen::Map<Eigen::Vector3d>(palm.mutable_data() + 3 * f).setZero();
                status.mutable_data()[f] = static_cast<std::int8_t>(r.status);
              }
            }
          }
          py::dict out;
          out["distance"] = distance;
          out["palm_in_cam"] = palm;
          out["status"] = status;
          out["ok"] = status.attr("__eq__")(0);
          return Namespace(out);
        }, py::arg("camera"), py::arg("keypoints_px"), py::arg("scores") = py::none(),
        py::arg("side") = "right", py::arg("model") = "hoikit", py::arg("alpha") = 0.0,
        py::arg("beta") = 0.0,
        py::arg("min_keypoint_score") = ObservationOptions{}.min_keypoint_score, R"doc(
The distance (metres) of one hand per frame from its 21 keypoints in one camera:
keypoints_px (F, 21, 2) as detected (distorted), scores (F, 21) (default 1). Models:
'hoikit' (robust palm PnP with the average hand's palm; palm_in_cam is the palm centre
in the camera frame) or 'model1' (seed 000's similar triangles with [22]'s pitch
correction; camera angles alpha, beta in radians). Keywords: PalmPoseOptions. Returns
distance (F,), palm_in_cam (F, 3), status (F,) (RangeStatus: 0 ok, 1 too few keypoints,
..., see range_status_names), ok (F,); a frame without a distance has distance 0.)doc");
  m.def("range_status_names", [] {
    std::vector<std::string> names;
    for (RangeStatus s : {RangeStatus::kOk, RangeStatus::kTooFewKeypoints,
                          RangeStatus::kOutsideCalibration, RangeStatus::kNoCalibration,
                          RangeStatus::kNoSolution, RangeStatus::kMissingTriangle}) {
      names.emplace_back(RangeStatusName(s));
    }
    return names;
  }, "The names of range_hands' status codes, by value.");
  m.def("similar_triangle_distance", &SimilarTriangleDistance, py::arg("physical_length"),
        py::arg("pixel_length"), py::arg("focal"),
        "f * L / l: a length L (metres) seen l pixels long by a focal length f (pixels).");
  m.def("camera_pose_ranging", [](double longitudinal, const Eigen::Vector2d& image_offset,
                                  const Eigen::Vector2d& focal_xy, double alpha, double beta) {
          const CameraPoseRange r =
              CameraPoseRanging(longitudinal, image_offset, focal_xy, CameraAngles{alpha, beta});
          py::dict out;
          out["longitudinal"] = r.longitudinal;
          out["d"] = r.d;
          out["d1"] = r.d1;
          out["distance"] = r.distance;
          return out;
        }, py::arg("longitudinal"), py::arg("image_offset"), py::arg("focal_xy"),
        py::arg("alpha") = 0.0, py::arg("beta") = 0.0, R"doc(
Seed 000 §3.2 (Eq. 9-14): the hand-to-lens distance sqrt(H^2 + d^2 + d1^2) from the
longitudinal distance H (metres), the palm's undistorted pixel offset from the principal
point (x right, y down) and the camera angles alpha (about world x), beta (about y).)doc");
}

}  // namespace hoikit::python
