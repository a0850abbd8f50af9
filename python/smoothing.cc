// multiview/smooth_triangulation.h: the hand keypoints of a whole sequence
// re-estimated jointly, with a motion prior and constant bone lengths, after the
// per-frame robust triangulation.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "hoikit/camera/rig.h"
#include "hoikit/hand/keypoints.h"
#include "hoikit/multiview/hand_batch.h"
#include "hoikit/multiview/smooth_triangulation.h"
#include "options.h"
#include "triangulation.h"

namespace hoikit::python {
namespace {

void BindSmoothOptions(py::module_& m) {
  py::enum_<SmoothLoss>(m, "SmoothLoss")
      .value("trivial", SmoothLoss::kTrivial)
      .value("huber", SmoothLoss::kHuber)
      .value("cauchy", SmoothLoss::kCauchy)
      .value("anipose", SmoothLoss::kSoftL1PerAxis);
  py::enum_<SmoothLinearSolver>(m, "SmoothLinearSolver")
      .value("conjugate_gradients", SmoothLinearSolver::kConjugateGradients)
      .value("sparse_cholesky", SmoothLinearSolver::kSparseCholesky);
  py::class_<HandTrackOptions>(m, "HandTrackOptions")
      .def(py::init<>())
      .def_readwrite("max_gap_s", &HandTrackOptions::max_gap_s)
      .def_readwrite("frame_interval_s", &HandTrackOptions::frame_interval_s);
  using O = SmoothTriangulationOptions;
  py::class_<O>(m, "SmoothTriangulationOptions",
                "Options of the smooth triangulation (multiview/smooth_triangulation.h).")
      .def(py::init<>())
      .def_readwrite("sigma_px", &O::sigma_px)
      .def_readwrite("default_sigma_px", &O::default_sigma_px)
      .def_readwrite("loss", &O::loss)
      .def_readwrite("loss_scale", &O::loss_scale)
      .def_readwrite("all_views", &O::all_views)
      .def_readwrite("weight_by_score", &O::weight_by_score)
      .def_readwrite("temporal_order", &O::temporal_order)
      .def_readwrite("acceleration_sigma", &O::acceleration_sigma)
      .def_readwrite("velocity_sigma", &O::velocity_sigma)
      .def_readwrite("bone_lengths", &O::bone_lengths)
      .def_readwrite("palm_edges", &O::palm_edges)
      .def_readwrite("bone_sigma_m", &O::bone_sigma_m)
      .def_readwrite("tracks", &O::tracks)
      .def_readwrite("max_gap_frames", &O::max_gap_frames)
      .def_readwrite("reclassify_rounds", &O::reclassify_rounds)
      .def_readwrite("reclassify_sigmas", &O::reclassify_sigmas)
      .def_readwrite("min_radius_px", &O::min_radius_px)
      .def_readwrite("max_iterations", &O::max_iterations)
      .def_readwrite("function_tolerance", &O::function_tolerance)
      .def_readwrite("linear_solver", &O::linear_solver);
  using S = SmoothTriangulationSummary;
  py::class_<S>(m, "SmoothTriangulationSummary")
      .def_readonly("hand_frames", &S::hand_frames)
      .def_readonly("segments", &S::segments)
      .def_readonly("measured_points", &S::measured_points)
      .def_readonly("filled_points", &S::filled_points)
      .def_readonly("missing_points", &S::missing_points)
      .def_readonly("skipped_frames", &S::skipped_frames)
      .def_readonly("valid_before", &S::valid_before)
      .def_readonly("valid_after", &S::valid_after)
      .def_readonly("iterations", &S::iterations)
      .def_readonly("initial_cost", &S::initial_cost)
      .def_readonly("final_cost", &S::final_cost)
      .def_readonly("row_times", &S::row_times)
      .def_readonly("seconds", &S::seconds)
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "SmoothTriangulationSummary",
                      {"hand_frames", "segments", "measured_points", "filled_points",
                       "missing_points", "iterations", "initial_cost", "final_cost",
                       "seconds"});
      });
}

}  // namespace

void BindSmoothing(py::module_& m) {
  BindSmoothOptions(m);
  m.def("smooth_triangulate", [](const Rig& rig, py::handle pixels, py::handle scores,
                                 py::handle times, py::object triangulation,
                                 py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<SmoothTriangulationOptions>(
              kwargs, {{"tracks_", "tracks"}});
          const BatchTriangulationOptions per_frame_options =
              triangulation.is_none() ? BatchTriangulationOptions{}
                                      : triangulation.cast<BatchTriangulationOptions>();
          per_frame_options.Check();
          const ViewSet views = ViewSet::FromRig(rig);
          const py::ssize_t nv = views.size();
          Array px = AsArray(pixels, "pixels", {-1, nv, kNumHandKeypoints, 2},
                             "(F, V, 21, 2) with V the rig's cameras");
          const py::ssize_t frames = px.shape(0);
          Array t = AsArray(times, "times", {frames}, "(F,)");
          RequireFinite(t, "times");
          // (F, V, 21, 2) -> (F * 21, V, 2): one batch point per frame and keypoint.
          py::object np = py::module_::import("numpy");
          py::object points_px = np.attr("ascontiguousarray")(
              px.attr("transpose")(0, 2, 1, 3)).attr("reshape")(frames * kNumHandKeypoints, nv, 2);
          py::object points_scores = py::none();
          if (!scores.is_none()) {
            Array sc = AsArray(scores, "scores", {frames, nv, kNumHandKeypoints}, "(F, V, 21)");
            points_scores = np.attr("ascontiguousarray")(sc.attr("transpose")(0, 2, 1))
                                .attr("reshape")(frames * kNumHandKeypoints, nv);
          }
          const PixelObservations obs = BuildPointBatch(views, points_px, points_scores);
          HandBatch hands;
          hands.batch = obs.batch;
          for (py::ssize_t f = 0; f < frames; ++f) {
            for (int k = 0; k < kNumHandKeypoints; ++k) {
              hands.keys.push_back(PointKey{static_cast<std::uint32_t>(f), HandSide::kRight,
                                            static_cast<std::uint8_t>(k)});
            }
          }
          hands.unmatched_frames.assign(nv, 0);
          hands.duplicate_sides.assign(nv, 0);
          hands.undistortion_failures = obs.undistortion_failures;
          const std::vector<double> row_time(t.data(), t.data() + frames);
          BatchTriangulation per_frame;
          SmoothTriangulation smooth;
          {
            py::gil_scoped_release release;
            per_frame = TriangulateBatch(views, hands.batch, per_frame_options);
            smooth = SmoothTriangulate(views, hands, row_time, per_frame, options);
          }
          py::object result = RobustResult(smooth.result, obs, nv);
          py::object per_frame_result = RobustResult(per_frame, obs, nv);
          py::array_t<std::uint8_t> origin(frames * kNumHandKeypoints);
          for (std::size_t p = 0; p < smooth.origin.size(); ++p) {
            origin.mutable_data()[p] = static_cast<std::uint8_t>(smooth.origin[p]);
          }
          // Back to (F, 21, ...) per hand keypoint.
          for (const char* name : {"points_in_rig", "ok", "status", "valid", "num_valid",
                                   "reprojection_error_px", "num_hypotheses"}) {
            for (py::object r : {result, per_frame_result}) {
              py::array a = r.attr(name);
              std::vector<py::ssize_t> shape = {frames, kNumHandKeypoints};
              for (py::ssize_t i = 1; i < a.ndim(); ++i) shape.push_back(a.shape(i));
              r.attr(name) = a.attr("reshape")(shape);
            }
          }
          result.attr("origin") = origin.attr("reshape")(frames, kNumHandKeypoints);
          result.attr("per_frame") = per_frame_result;
          result.attr("edge_length_m") =
              smooth.edge_length_m.empty() ? std::vector<double>{} : smooth.edge_length_m[0];
          result.attr("smoothing") = smooth.summary;
          return result;
        }, py::arg("rig"), py::arg("pixels"), py::arg("scores") = py::none(),
        py::arg("times"), py::arg("triangulation") = py::none(), R"doc(
One hand's 21 keypoints over F frames, triangulated per frame (triangulate_robust with
`triangulation`, a BatchTriangulationOptions, default its defaults) and then refined
jointly over time: robust 2D term per view, acceleration prior (2 m/s^2), constant bone
lengths (2 mm). pixels (F, V, 21, 2) (NaN = not seen), scores (F, V, 21) or None,
times (F,) seconds. Keywords: the fields of SmoothTriangulationOptions (HandTrackOptions
with "tracks_"). Returns what triangulate_robust does, shaped (F, 21, ...), plus origin
(F, 21) (0 measured, 1 filled, 2 missing), per_frame (the first pass), edge_length_m
(HandLengthEdges order) and `smoothing` (SmoothTriangulationSummary).)doc");
}

}  // namespace hoikit::python
