#include "hand_detections.h"

namespace hoikit::python {

HandSide SideByName(const std::string& side) {
  if (side == "right") return HandSide::kRight;
  if (side == "left") return HandSide::kLeft;
  throw py::value_error("side: expected 'right' or 'left', got '" + side + "'");
}

std::vector<HandDetection> HandDetections(py::handle keypoints_px, py::handle scores,
                                          const std::string& side) {
  Array px = AsArray(keypoints_px, "keypoints_px", {-1, kNumHandKeypoints, 2}, "(F, 21, 2)");
  const py::ssize_t frames = px.shape(0);
  const bool has_scores = !scores.is_none();
  Array sc;
  if (has_scores) sc = AsArray(scores, "scores", {frames, kNumHandKeypoints}, "(F, 21)");
  const HandSide hand_side = SideByName(side);
  std::vector<HandDetection> out(frames);
  for (py::ssize_t f = 0; f < frames; ++f) {
    out[f].side = hand_side;
    out[f].score = 1.0;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const double* u = px.data() + (f * kNumHandKeypoints + k) * 2;
      out[f].keypoints[k].pixel = Eigen::Vector2d(u[0], u[1]);
      out[f].keypoints[k].score = has_scores ? sc.data()[f * kNumHandKeypoints + k] : 1.0;
    }
  }
  return out;
}

}  // namespace hoikit::python
