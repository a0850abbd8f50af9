#include "hoikit/detect/landmark_model.h"

#include "hoikit/core/error.h"
#include "hoikit/detect/palm_detector.h"

namespace hoikit {

HandLandmarks LandmarksFromOutputs(const float* landmarks, const float* world,
                                   double presence, double handedness,
                                   const CropRegion& region) {
  HandLandmarks out;
  out.region = region;
  out.presence = presence;
  out.left_if_mirrored = handedness;
  const double s = LandmarkModel::kInputSize;
  const Eigen::Matrix2d rot = RotationMatrix(region.rotation);
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    const float* p = landmarks + 3 * i;
    const Eigen::Vector2d xy = ImageFromCrop(region, Eigen::Vector2d(p[0] / s, p[1] / s));
    // MediaPipe scales z by 1 / 0.4 (normalize_z) for its training distribution.
    out.image[i] = Eigen::Vector3d(xy.x(), xy.y(), p[2] / s / 0.4 * region.width);
    const float* w = world + 3 * i;
    const Eigen::Vector2d wxy = rot * Eigen::Vector2d(w[0], w[1]);
    out.world[i] = Eigen::Vector3d(wxy.x(), wxy.y(), w[2]);
  }
  return out;
}

LandmarkModel::LandmarkModel(const std::filesystem::path& onnx) : net_(LoadOnnx(onnx)) {
  output_names_ = {"landmarks", "presence", "handedness", "world_landmarks"};
}

HandLandmarks LandmarkModel::Run(const cv::Mat& rgb, const CropRegion& region) {
  net_.setInput(CropToBlob(rgb, region, kInputSize, cv::BORDER_REPLICATE));
  std::vector<cv::Mat> outs;
  net_.forward(outs, output_names_);
  if (outs[0].total() != 63 || outs[3].total() != 63 || outs[1].total() != 1 ||
      outs[2].total() != 1) {
    ThrowBadInput("hand landmark model outputs have unexpected sizes", {},
                  "re-create the models with `make models`");
  }
  return LandmarksFromOutputs(outs[0].ptr<float>(), outs[3].ptr<float>(),
                              outs[1].at<float>(0), outs[2].at<float>(0), region);
}

}  // namespace hoikit
