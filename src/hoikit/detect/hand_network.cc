#include "hoikit/detect/hand_network.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hoikit/core/error.h"
#include "hoikit/detect/palm_detector.h"

namespace hoikit {
namespace {

// A block [offset, offset + count) of the output must lie within [0, size).
void CheckBlock(const HandNetworkSpec& spec, int offset, int count, const char* field) {
  if (offset < 0 || offset + count > spec.size) {
    ThrowBadInput("the block of " + std::to_string(count) + " values at " +
                      std::to_string(offset) + " does not fit in the " +
                      std::to_string(spec.size) + " outputs (output.size)",
                  ErrorLocation(spec.source, 0, field));
  }
}

ErrorLocation SpecField(const HandNetworkSpec& spec, const std::string& field) {
  return ErrorLocation(spec.source.empty() ? spec.model.string() : spec.source, 0, field);
}

}  // namespace

void HandNetworkSpec::Check() const {
  const auto bad = [&](const char* field, const std::string& what) {
    ThrowBadInput(what, ErrorLocation(source, 0, field));
  };
  if (width < 1 || width > 4096) bad("input.width", "must be 1..4096");
  if (height < 1 || height > 4096) bad("input.height", "must be 1..4096");
  for (int c = 0; c < 3; ++c) {
    if (!(std[c] > 0.0)) bad("input.std", "must be positive");
  }
  if (!(box_scale >= 1.0 && box_scale <= 10.0)) bad("input.box_scale", "must be 1..10");
  if (size < 1) bad("output.size", "must be at least 1");
  if (type == HandNetworkOutput::kMano) {
    if (shape_size < 0 || shape_size > 300) bad("output.shape_size", "must be 0..300");
    CheckBlock(*this, pose_offset, kMeshFullPoseDims, "output.pose_offset");
    CheckBlock(*this, shape_offset, shape_size, "output.shape_offset");
    if (camera_offset != -1) CheckBlock(*this, camera_offset, 3, "output.camera_offset");
  } else {
    if (keypoint_dims != 2 && keypoint_dims != 3)
      bad("output.keypoint_dims", "must be 2 or 3");
    CheckBlock(*this, keypoint_offset, kNumHandKeypoints * keypoint_dims,
               "output.keypoint_offset");
  }
}

HandMeshParameters HandNetworkResult::Parameters() const {
  HandMeshParameters p;
  p.global_rotation = full_pose.head<3>();
  p.hand_pose = full_pose.tail<kMeshHandPoseDims>();
  p.shape = shape;
  p.translation = translation;
  return p;
}

CropRegion HandCropOfBox(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px,
                         double box_scale) {
  const Eigen::Vector2d extent = max_px - min_px;
  CropRegion region;
  region.center = 0.5 * (min_px + max_px);
  region.width = region.height = box_scale * std::max(extent.x(), extent.y());
  return region;
}

HandNetworkResult HandFromNetworkOutput(const std::vector<float>& values,
                                        const HandNetworkSpec& spec,
                                        const HandMeshModelPair& models, HandSide side,
                                        const CropRegion& region, const Camera* camera) {
  if (static_cast<int>(values.size()) != spec.size) {
    ThrowBadInput("the network gave " + std::to_string(values.size()) +
                      " values, the spec " + std::to_string(spec.size),
                  SpecField(spec, "output.size"));
  }
  for (float v : values) {
    if (!std::isfinite(v))
      ThrowBadInput("the network gave a value that is not finite",
                    SpecField(spec, "output"));
  }
  const auto value = [&](int i) {
    return static_cast<double>(values[static_cast<std::size_t>(i)]);
  };
  const bool left = side == HandSide::kLeft;
  const bool mirrored = left && spec.mirror_left;
  HandNetworkResult r;
  r.side = side;
  r.type = spec.type;
  if (spec.type == HandNetworkOutput::kKeypoints) {
    if (spec.keypoint_dims == 2) {
      std::array<Eigen::Vector2d, kNumHandKeypoints> pixels;
      const Eigen::Vector2d to_normalised =
          spec.normalised ? Eigen::Vector2d(1.0, 1.0)
                          : Eigen::Vector2d(1.0 / spec.width, 1.0 / spec.height);
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        const int i = spec.keypoint_offset + 2 * k;
        pixels[k] = ImageFromCrop(
            region, Eigen::Vector2d(value(i), value(i + 1)).cwiseProduct(to_normalised));
      }
      r.pixels = pixels;
      return r;
    }
    std::array<Eigen::Vector3d, kNumHandKeypoints> keypoints;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const int i =
          spec.keypoint_offset + 3 * (spec.mano_order ? kMano21OfKeypoint[k] : k);
      keypoints[k] = Eigen::Vector3d(value(i), value(i + 1), value(i + 2));
    }
    const Eigen::Vector3d wrist = keypoints[kWrist];
    for (Eigen::Vector3d& p : keypoints) p -= wrist;
    r.keypoints = keypoints;
    return r;
  }

  // MANO parameters; a mirrored right hand becomes the left model's (x, -y, -z).
  const HandMeshModel& model = *models[left ? 0 : 1];
  for (int i = 0; i < kMeshFullPoseDims; ++i) {
    const double sign = mirrored && i % 3 != 0 ? -1.0 : 1.0;
    r.full_pose(i) = sign * value(spec.pose_offset + i);
  }
  r.shape = Eigen::VectorXd::Zero(model.num_shape());
  for (int i = 0; i < spec.shape_size; ++i) r.shape(i) = value(spec.shape_offset + i);
  r.space.flat_hand_mean = spec.flat_hand_mean;
  if (spec.camera_offset >= 0 && camera != nullptr) {
    const double s = value(spec.camera_offset);
    const double tx = (mirrored ? -1.0 : 1.0) * value(spec.camera_offset + 1);
    const double ty = value(spec.camera_offset + 2);
    if (!(s > 0.0)) {
      ThrowBadInput(
          "the weak-perspective scale is " + std::to_string(s) + ", not positive",
          SpecField(spec, "output.camera_offset"));
    }
    const double b = region.width;  // square crop, pixels
    const double f = 0.5 * (camera->fx() + camera->fy());
    r.translation = {tx + 2.0 * (region.center.x() - camera->cx()) / (s * b),
                     ty + 2.0 * (region.center.y() - camera->cy()) / (s * b),
                     2.0 * f / (s * b)};
    r.in_camera = true;
  }
  PosedHandMesh mesh = PoseHandMesh(model, r.space, r.Parameters());
  if (!r.in_camera) {
    // Root-relative: the wrist keypoint at the origin.
    r.translation = -mesh.keypoints[kWrist];
    for (Eigen::Vector3d& p : mesh.keypoints) p += r.translation;
  }
  r.keypoints = mesh.keypoints;
  return r;
}

HandNetwork::HandNetwork(const HandNetworkSpec& spec, HandMeshModelPair models)
    : spec_(spec), models_(std::move(models)) {
  spec_.Check();
  if (spec_.type == HandNetworkOutput::kMano) {
    for (const auto& m : models_) {
      if (!m) ThrowUsage("HandNetwork needs both hand models");
      if (m->num_shape() < spec_.shape_size) {
        ThrowBadInput("the spec has " + std::to_string(spec_.shape_size) +
                          " shape values, the hand model only " +
                          std::to_string(m->num_shape()) + " shape directions",
                      SpecField(spec_, "output.shape_size"));
      }
    }
  }
  net_ = LoadOnnx(spec_.model);
  std::vector<std::string> names = net_.getLayerNames();
  for (const std::string& n : net_.getUnconnectedOutLayersNames()) names.push_back(n);
  for (const std::string& output : spec_.outputs) {
    if (std::find(names.begin(), names.end(), output) == names.end()) {
      ThrowBadInput(
          "the ONNX model " + spec_.model.string() + " has no output '" + output + "'",
          SpecField(spec_, "output.names"));
    }
  }
  const int sizes[4] = {1, 3, spec_.height, spec_.width};
  const std::vector<float> out = Forward(cv::Mat(4, sizes, CV_32F, cv::Scalar(0.0f)));
  if (static_cast<int>(out.size()) != spec_.size) {
    ThrowBadInput(
        "the model-spec does not match the ONNX outputs: " + spec_.model.string() +
            " gives " + std::to_string(out.size()) + " values, the spec's " +
            "output.size is " + std::to_string(spec_.size),
        SpecField(spec_, "output.size"), "fix the spec's output.size / output.names");
  }
}

std::vector<float> HandNetwork::Forward(const cv::Mat& blob) {
  std::vector<cv::Mat> outs;
  try {
    net_.setInput(blob);
    if (spec_.outputs.empty()) {
      outs.push_back(net_.forward());
    } else {
      net_.forward(outs, spec_.outputs);
    }
  } catch (const cv::Exception& e) {
    ThrowBadInput("the model-spec does not match the ONNX model " + spec_.model.string() +
                      ": " + e.what(),
                  SpecField(spec_, "input.width"),
                  "check the spec's input.width / input.height and output.names against "
                  "the model");
  }
  std::vector<float> values;
  for (const cv::Mat& m : outs) {
    const cv::Mat flat = m.isContinuous() ? m : m.clone();
    const float* p = flat.ptr<float>();
    values.insert(values.end(), p, p + flat.total());
  }
  return values;
}

HandNetworkResult HandNetwork::Run(const cv::Mat& rgb, const CropRegion& region,
                                   HandSide side, const Camera* camera) {
  if (region.rotation != 0.0 || region.width != region.height) {
    ThrowUsage("HandNetwork::Run takes a square unrotated crop (HandCropOfBox)");
  }
  const bool mirrored = side == HandSide::kLeft && spec_.mirror_left &&
                        spec_.type == HandNetworkOutput::kMano;
  const cv::Mat blob =
      NormalisedCropBlob(rgb, region, cv::Size(spec_.width, spec_.height), spec_.bgr,
                         spec_.mean, spec_.std, mirrored);
  return HandFromNetworkOutput(Forward(blob), spec_, models_, side, region, camera);
}

}  // namespace hoikit
