#include "hoikit/pipeline/handover_network_source.h"

#include <algorithm>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string_view>

#include "hoikit/core/check.h"
#include "hoikit/detect/object_model_files.h"

namespace hoikit {

void HandoverNetworkOptions::Check() const {
  hands.Check();
  objects.Check();
  HOIKIT_CHECK_OPTION(HandoverNetworkOptions, min_box_presence,
                      min_box_presence >= 0 && min_box_presence <= 1);
}

std::string HandoverClassName(int class_id) {
  static const std::map<std::string_view, std::string> kNames = {
      {"Coffee cup", "cup"}, {"Mug", "mug"},       {"Bottle", "bottle"},
      {"Box", "box"},        {"Book", "book"},     {"Camera", "camera"},
      {"Footwear", "shoe"},  {"Boot", "shoe"},     {"High heels", "shoe"}};
  if (class_id < 0 || class_id >= kNumOidV4Classes) return {};
  const auto it = kNames.find(OidV4ClassNames()[static_cast<std::size_t>(class_id)]);
  return it == kNames.end() ? std::string() : it->second;
}

namespace {

std::optional<BoxCategory> BoxModelOf(const std::string& class_name) {
  if (class_name == "cup" || class_name == "mug") return BoxCategory::kCup;
  if (class_name == "camera") return BoxCategory::kCamera;
  if (class_name == "shoe") return BoxCategory::kSneakers;
  return std::nullopt;
}

// The hand's box: its detected keypoints' bounding box.
HandObservation ObserveHand(const HandDetection& hand) {
  HandObservation o;
  o.side = hand.side;
  o.score = hand.score;
  o.keypoints = hand.keypoints;
  bool first = true;
  for (const Keypoint2D& k : hand.keypoints) {
    if (!(k.score > 0)) continue;
    if (first) {
      o.box = {k.pixel.x(), k.pixel.y(), k.pixel.x(), k.pixel.y()};
      first = false;
    }
    o.box.x0 = std::min(o.box.x0, k.pixel.x());
    o.box.y0 = std::min(o.box.y0, k.pixel.y());
    o.box.x1 = std::max(o.box.x1, k.pixel.x());
    o.box.y1 = std::max(o.box.y1, k.pixel.y());
  }
  return o;
}

}  // namespace

NetworkFrameSource::NetworkFrameSource(std::unique_ptr<FrameStream> frames,
                                       const ObjectClasses& classes,
                                       const HandoverNetworkOptions& options)
    : frames_(std::move(frames)),
      classes_(classes),
      options_(options),
      hands_([&] {
        options.Check();
        HandTrackerOptions o = options.hands;
        o.track = true;
        return o;
      }()),
      detector_(FindObjectModels(options.hands.models_dir, BoxCategory::kCup).detector,
                options.objects) {}

std::optional<HandoverInput> NetworkFrameSource::Next() {
  std::optional<StreamFrame> frame = frames_->Next();
  if (!frame) return std::nullopt;
  frame_ = std::move(*frame);
  cv::cvtColor(frame_.bgr, rgb_, cv::COLOR_BGR2RGB);
  HandoverInput input;
  input.frame = frame_.index;
  input.t = frame_.t;
  input.source = frame_.name.empty() ? frames_->Describe() + " frame " +
                                           std::to_string(frame_.index)
                                     : frame_.name;
  for (const HandDetection& h : hands_.Process(frame_.bgr)) {
    input.hands.push_back(ObserveHand(h));
  }
  for (const ObjectBox& b : detector_.Detect(rgb_)) {
    const std::string name = HandoverClassName(b.class_id);
    if (name.empty() || !classes_.count(name)) continue;
    ObjectObservation o;
    o.class_name = name;
    o.score = b.score;
    o.box = {b.center.x() - 0.5 * b.size.x(), b.center.y() - 0.5 * b.size.y(),
             b.center.x() + 0.5 * b.size.x(), b.center.y() + 0.5 * b.size.y()};
    input.objects.push_back(o);
  }
  return input;
}

std::optional<std::vector<ObjectKeypoint>> NetworkFrameSource::Keypoints(
    const HandoverInput& input, int object) {
  if (object < 0 || object >= static_cast<int>(input.objects.size())) return std::nullopt;
  const ObjectObservation& o = input.objects[static_cast<std::size_t>(object)];
  const std::optional<BoxCategory> category = BoxModelOf(o.class_name);
  if (!category) return std::nullopt;
  std::unique_ptr<BoxKeypointModel>& model = box_models_[*category];
  if (!model) {
    model = std::make_unique<BoxKeypointModel>(
        FindObjectModels(options_.hands.models_dir, *category).keypoints);
  }
  ObjectBox box;
  box.center = o.box.Centre();
  box.size = {o.box.Width(), o.box.Height()};
  const BoxKeypoints found = model->Run(rgb_, BoxKeypointCrop(box));
  ++keypoint_runs_;
  if (found.presence < options_.min_box_presence) return std::nullopt;
  std::vector<ObjectKeypoint> keypoints;
  for (const Eigen::Vector2d& p : found.image) keypoints.push_back({p, found.presence});
  return keypoints;
}

}  // namespace hoikit
