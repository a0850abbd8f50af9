#include "hoikit/io/hands/keypoint_import.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

using nlohmann::json;

// Collects frames by number (several records of one frame merge their hands).
class FrameCollector {
 public:
  explicit FrameCollector(const KeypointImportOptions& options) : options_(options) {}

  KeypointFrame& Frame(std::int64_t number) {
    KeypointFrame& frame = frames_[number];
    frame.frame = number;
    frame.camera = options_.camera;
    return frame;
  }
  void AddHand(std::int64_t number, HandDetection hand) {
    // A keypoint outside the image is the detector's extrapolation, not an
    // observation: keep the hand, drop the keypoint (score 0, pixel on the border).
    for (Keypoint2D& k : hand.keypoints) {
      const bool outside =
          k.pixel.x() < -0.5 || k.pixel.y() < -0.5 ||
          (options_.image_width > 0 && k.pixel.x() > options_.image_width - 0.5) ||
          (options_.image_height > 0 && k.pixel.y() > options_.image_height - 0.5);
      if (!outside) continue;
      k.score = 0.0;
      k.pixel = k.pixel.cwiseMax(-0.5);
      if (options_.image_width > 0) k.pixel.x() = std::min(k.pixel.x(), options_.image_width - 0.5);
      if (options_.image_height > 0) k.pixel.y() = std::min(k.pixel.y(), options_.image_height - 0.5);
      ++num_outside_;
    }
    if (options_.swap_handedness) {
      hand.side = hand.side == HandSide::kLeft ? HandSide::kRight : HandSide::kLeft;
    }
    Frame(number).hands.push_back(std::move(hand));
    ++num_hands_;
  }
  void Finish(KeypointImport* out) {
    for (auto& [number, frame] : frames_) out->frames.push_back(std::move(frame));
    out->num_hands = num_hands_;
    out->num_outside_image = num_outside_;
  }

 private:
  const KeypointImportOptions& options_;
  std::map<std::int64_t, KeypointFrame> frames_;
  int num_hands_ = 0;
  int num_outside_ = 0;
};

double Number(const json& value) {
  if (!value.is_number()) throw std::runtime_error("a coordinate is not a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw std::runtime_error("a coordinate is not finite");
  return x;
}

// A hand from a flat [x, y, c] x 21 array (OpenPose, COCO); nullopt when no keypoint
// is detected. `binary_visibility`: c is COCO's v flag (0 = not labelled) -> score 1.
std::optional<HandDetection> FlatHand(const json& flat, std::size_t offset, HandSide side,
                                      bool binary_visibility) {
  if (!flat.is_array() || flat.size() < offset + 3 * kNumHandKeypoints) {
    throw std::runtime_error("a hand has fewer than 21 [x, y, c] triples");
  }
  HandDetection hand;
  hand.side = side;
  double sum = 0.0;
  int detected = 0;
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const double x = Number(flat[offset + 3 * k]);
    const double y = Number(flat[offset + 3 * k + 1]);
    double c = Number(flat[offset + 3 * k + 2]);
    if (binary_visibility) c = c > 0.0 ? 1.0 : 0.0;
    if (!(c > 0.0)) continue;
    hand.keypoints[k] = {{x, y}, std::min(c, 1.0)};
    sum += std::min(c, 1.0);
    ++detected;
  }
  if (detected == 0) return std::nullopt;
  hand.score = sum / detected;
  return hand;
}

// MMPose instance: "keypoints" [[x, y]...K], "keypoint_scores" [K].
void MmposeInstance(const json& instance, std::int64_t frame,
                    const KeypointImportOptions& options, FrameCollector* frames) {
  const json& keypoints = instance.at("keypoints");
  const json& scores = instance.at("keypoint_scores");
  if (!keypoints.is_array() || !scores.is_array() || keypoints.size() != scores.size()) {
    throw std::runtime_error("keypoints and keypoint_scores differ in length");
  }
  json flat = json::array();
  for (std::size_t k = 0; k < keypoints.size(); ++k) {
    flat.push_back(keypoints[k].at(0));
    flat.push_back(keypoints[k].at(1));
    flat.push_back(scores[k]);
  }
  std::vector<std::pair<std::size_t, HandSide>> hands;
  if (keypoints.size() == 133) {
    hands = {{91, HandSide::kLeft}, {112, HandSide::kRight}};
  } else if (keypoints.size() == kNumHandKeypoints) {
    if (!options.side) {
      ThrowUsage("21-keypoint MMPose predictions: which hand is it?",
                 "give the side (--side left|right)");
    }
    hands = {{0, *options.side}};
  } else {
    throw std::runtime_error(std::to_string(keypoints.size()) +
                             " keypoints: neither COCO-WholeBody (133) nor a hand (21)");
  }
  for (const auto& [first, side] : hands) {
    if (auto hand = FlatHand(flat, 3 * first, side, false)) {
      frames->AddHand(frame, std::move(*hand));
    }
  }
}

void ImportMediaPipeRecord(const json& record, std::int64_t frame,
                           const KeypointImportOptions& options, FrameCollector* frames,
                           bool* has_time) {
  const bool tasks = record.contains("hand_landmarks");
  const json& landmarks = tasks ? record.at("hand_landmarks")
                                : record.value("multi_hand_landmarks", json::array());
  const json& handedness =
      tasks ? record.at("handedness") : record.value("multi_handedness", json::array());
  const json world = tasks ? record.value("hand_world_landmarks", json::array())
                           : record.value("multi_hand_world_landmarks", json::array());
  KeypointFrame& out = frames->Frame(frame);
  if (record.contains("timestamp_ms")) {
    out.t = Number(record.at("timestamp_ms")) * 1e-3;
    *has_time = true;
  }
  if (landmarks.size() != handedness.size()) {
    throw std::runtime_error("landmarks and handedness list different numbers of hands");
  }
  for (std::size_t h = 0; h < landmarks.size(); ++h) {
    const json& points = tasks ? landmarks[h] : landmarks[h].at("landmark");
    const json& category =
        tasks ? handedness[h].at(0) : handedness[h].at("classification").at(0);
    const std::string label =
        tasks ? category.value("category_name", category.value("display_name", ""))
              : category.value("label", "");
    HandDetection hand;
    if (label == "Left" || label == "left") {
      hand.side = HandSide::kLeft;
    } else if (label == "Right" || label == "right") {
      hand.side = HandSide::kRight;
    } else {
      throw std::runtime_error("handedness '" + label + "' is not Left or Right");
    }
    hand.score = Number(category.at("score"));
    if (!points.is_array() || points.size() != kNumHandKeypoints) {
      throw std::runtime_error("a hand has not 21 landmarks");
    }
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      hand.keypoints[k] = {{Number(points[k].at("x")) * options.image_width - 0.5,
                            Number(points[k].at("y")) * options.image_height - 0.5},
                           std::clamp(hand.score, 1e-6, 1.0)};
    }
    if (h < world.size()) {
      const json& w = tasks ? world[h] : world[h].at("landmark");
      std::array<Eigen::Vector3d, kNumHandKeypoints> world_points;
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        world_points[k] = {Number(w.at(k).at("x")), Number(w.at(k).at("y")),
                           Number(w.at(k).at("z"))};
      }
      hand.world = world_points;
    }
    frames->AddHand(frame, std::move(hand));
  }
}

}  // namespace

bool ParseKeypointFormat(std::string_view name, KeypointFormat* format) {
  if (name == "mediapipe") {
    *format = KeypointFormat::kMediaPipe;
  } else if (name == "openpose") {
    *format = KeypointFormat::kOpenPose;
  } else if (name == "coco-wholebody" || name == "mmpose") {
    *format = KeypointFormat::kCocoWholeBody;
  } else {
    return false;
  }
  return true;
}

KeypointImport ImportKeypoints(const JsonDocuments& documents, KeypointFormat format,
                               const KeypointImportOptions& options) {
  if (format == KeypointFormat::kMediaPipe &&
      (options.image_width <= 0 || options.image_height <= 0)) {
    ThrowUsage("MediaPipe landmarks are normalised to the image: its size is needed",
               "give --width and --height (or --rig with the camera)");
  }
  KeypointImport out;
  out.skipped = documents.skipped;
  FrameCollector frames(options);
  std::int64_t ordinal = 0;
  for (const JsonDocument& document : documents.documents) {
    const std::int64_t default_frame = document.frame_in_name.value_or(ordinal);
    try {
      const json& value = document.value;
      switch (format) {
        case KeypointFormat::kMediaPipe: {
          const json records = value.is_array() ? value : json::array({value});
          for (const json& record : records) {
            const std::int64_t frame = record.contains("frame")
                                           ? record.at("frame").get<std::int64_t>()
                                       : record.contains("frame_index")
                                           ? record.at("frame_index").get<std::int64_t>()
                                       : records.size() == 1 ? default_frame
                                                             : ordinal;
            ImportMediaPipeRecord(record, frame, options, &frames, &out.has_time);
            ++ordinal;
          }
          continue;
        }
        case KeypointFormat::kOpenPose: {
          const std::int64_t frame = value.value("frame", default_frame);
          frames.Frame(frame);
          for (const json& person : value.at("people")) {
            for (const auto& [key, side] :
                 {std::pair{"hand_left_keypoints_2d", HandSide::kLeft},
                  std::pair{"hand_right_keypoints_2d", HandSide::kRight}}) {
              if (!person.contains(key) || person.at(key).empty()) continue;
              if (auto hand = FlatHand(person.at(key), 0, side, false)) {
                frames.AddHand(frame, std::move(*hand));
              }
            }
          }
          break;
        }
        case KeypointFormat::kCocoWholeBody: {
          if (value.is_object() && value.contains("annotations")) {
            for (const json& a : value.at("annotations")) {
              const std::int64_t frame = a.at("image_id").get<std::int64_t>();
              frames.Frame(frame);
              for (const auto& [key, side] :
                   {std::pair{"lefthand_kpts", HandSide::kLeft},
                    std::pair{"righthand_kpts", HandSide::kRight}}) {
                if (!a.contains(key)) continue;
                if (auto hand = FlatHand(a.at(key), 0, side, true)) {
                  frames.AddHand(frame, std::move(*hand));
                }
              }
            }
            break;
          }
          const json& info = value.is_object() && value.contains("instance_info")
                                 ? value.at("instance_info")
                                 : value;
          if (!info.is_array()) throw std::runtime_error("not a list of predictions");
          for (const json& item : info) {
            if (item.contains("instances")) {  // MMPose video: per frame
              const std::int64_t frame = item.at("frame_id").get<std::int64_t>();
              frames.Frame(frame);
              for (const json& instance : item.at("instances")) {
                MmposeInstance(instance, frame, options, &frames);
              }
            } else if (item.contains("image_id")) {  // COCO results
              const std::int64_t frame = item.at("image_id").get<std::int64_t>();
              frames.Frame(frame);
              const json& k = item.at("keypoints");
              if (k.size() != 133 * 3)
                throw std::runtime_error("keypoints are not 133 x 3");
              for (const auto& [first, side] :
                   {std::pair{91, HandSide::kLeft}, std::pair{112, HandSide::kRight}}) {
                if (auto hand = FlatHand(k, 3 * first, side, false)) {
                  frames.AddHand(frame, std::move(*hand));
                }
              }
            } else {  // MMPose image: a list of instances
              frames.Frame(default_frame);
              MmposeInstance(item, default_frame, options, &frames);
            }
          }
          break;
        }
      }
      ++ordinal;
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      out.skipped.push_back({0, document.source + ": " + e.what()});
      ++ordinal;
    }
  }
  frames.Finish(&out);
  return out;
}

}  // namespace hoikit
