#include "hoikit/detect/box_keypoint_model.h"

#include <algorithm>

#include "hoikit/core/error.h"
#include "hoikit/detect/palm_detector.h"

namespace hoikit {

std::string_view BoxCategoryName(BoxCategory category) {
  switch (category) {
    case BoxCategory::kCup: return "cup";
    case BoxCategory::kCamera: return "camera";
    case BoxCategory::kChair: return "chair";
    case BoxCategory::kSneakers: return "sneakers";
  }
  return "cup";
}

CropRegion BoxKeypointCrop(const ObjectBox& box, double scale) {
  CropRegion region;
  region.center = box.center;
  region.width = region.height = scale * std::max(box.size.x(), box.size.y());
  return region;
}

BoxKeypoints BoxKeypointsFromOutputs(const float* keypoints, double presence,
                                     const CropRegion& region) {
  BoxKeypoints out;
  out.region = region;
  out.presence = presence;
  const double s = BoxKeypointModel::kInputSize;
  for (int i = 0; i < kNumBoxModelKeypoints; ++i) {
    out.image[i] =
        ImageFromCrop(region, Eigen::Vector2d(keypoints[2 * i] / s, keypoints[2 * i + 1] / s));
  }
  return out;
}

BoxKeypointModel::BoxKeypointModel(const std::filesystem::path& onnx) : net_(LoadOnnx(onnx)) {
  output_names_ = {"keypoints", "presence"};
}

void BoxKeypointModel::Infer(const cv::Mat& rgb, const CropRegion& region) {
  net_.setInput(CropToBlob(rgb, region, kInputSize, cv::BORDER_REPLICATE));
  net_.forward(outputs_, output_names_);
}

BoxKeypoints BoxKeypointModel::Run(const cv::Mat& rgb, const CropRegion& region) {
  Infer(rgb, region);
  if (outputs_[0].total() != 2 * kNumBoxModelKeypoints || outputs_[1].total() != 1) {
    ThrowBadInput("box keypoint model outputs have unexpected sizes", {},
                  "re-create the models with `make models`");
  }
  return BoxKeypointsFromOutputs(outputs_[0].ptr<float>(), outputs_[1].at<float>(0), region);
}

}  // namespace hoikit
