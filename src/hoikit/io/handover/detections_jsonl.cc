#include "hoikit/io/handover/detections_jsonl.h"

#include <algorithm>
#include <limits>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/handover/json_fields.h"
#include "hoikit/object_pose/box_keypoints.h"

namespace hoikit {

using nlohmann::json;

namespace {

constexpr const char* kSessionFormat = "Handover session";

double Score(const json& v, const JsonWhere& w, const std::string& field) {
  const double s = FiniteNumber(v, w, field);
  if (s < 0.0 || s > 1.0) BadJsonField(w, field, "outside [0, 1]");
  return s;
}

// [[x, y, score] | null, ...] of `count`: pixels and scores.
std::vector<std::pair<Eigen::Vector2d, double>> KeypointArray(const json& v, std::size_t count,
                                                              const JsonWhere& w,
                                                              const std::string& field) {
  if (!v.is_array() || v.size() != count) {
    BadJsonField(w, field, "must be an array of " + std::to_string(count) + " [x, y, score]");
  }
  std::vector<std::pair<Eigen::Vector2d, double>> out(count, {Eigen::Vector2d::Zero(), 0.0});
  for (std::size_t i = 0; i < count; ++i) {
    const json& k = v[i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (k.is_null()) continue;
    if (!k.is_array() || k.size() != 3) BadJsonField(w, at, "must be [x, y, score] or null");
    out[i] = {{FiniteNumber(k[0], w, at), FiniteNumber(k[1], w, at)}, Score(k[2], w, at)};
  }
  return out;
}

json KeypointsJson(const std::vector<std::pair<Eigen::Vector2d, double>>& keypoints) {
  json out = json::array();
  for (const auto& [pixel, score] : keypoints) {
    out.push_back(score > 0.0 ? json::array({pixel.x(), pixel.y(), score}) : json());
  }
  return out;
}

}  // namespace

std::string DetectionsToJson(const HandoverDetections& d) {
  json j;
  j["frame"] = d.frame;
  j["t"] = d.t;
  j["hands"] = json::array();
  for (const HandObservation& h : d.hands) {
    std::vector<std::pair<Eigen::Vector2d, double>> k;
    for (const Keypoint2D& p : h.keypoints) k.emplace_back(p.pixel, p.score);
    j["hands"].push_back({{"side", std::string(HandSideName(h.side))},
                          {"score", h.score},
                          {"box", BoxJson(h.box)},
                          {"keypoints", KeypointsJson(k)}});
  }
  j["objects"] = json::array();
  for (const ObjectDetection& o : d.objects) {
    json oj = {{"class", o.observation.class_name},
               {"score", o.observation.score},
               {"box", BoxJson(o.observation.box)}};
    if (o.observation.track >= 0) oj["track"] = o.observation.track;
    if (o.keypoints) {
      std::vector<std::pair<Eigen::Vector2d, double>> k;
      for (const ObjectKeypoint& p : *o.keypoints) k.emplace_back(p.pixel, p.confidence);
      oj["keypoints"] = KeypointsJson(k);
    }
    j["objects"].push_back(std::move(oj));
  }
  return j.dump();
}

HandoverDetections ParseDetectionsLine(std::string_view line, const std::string& source,
                                       int line_number) {
  const JsonWhere w{source, line_number, kSessionFormat};
  const json j = ParseJsonLine(line, w);
  HandoverDetections d;
  d.frame = Integer(RequiredField(j, "frame", w), w, "frame");
  d.t = FiniteNumber(RequiredField(j, "t", w), w, "t");
  const json& hands = RequiredField(j, "hands", w);
  if (!hands.is_array()) BadJsonField(w, "hands", "not an array");
  for (std::size_t i = 0; i < hands.size(); ++i) {
    const std::string at = "hands[" + std::to_string(i) + "]";
    const json& hj = hands[i];
    HandObservation h;
    const std::optional<HandSide> side =
        ParseHandSide(String(RequiredField(hj, "side", w, at), w, at + ".side"));
    if (!side) BadJsonField(w, at + ".side", "must be \"left\" or \"right\"");
    h.side = *side;
    h.score = Score(RequiredField(hj, "score", w, at), w, at + ".score");
    const auto k = KeypointArray(RequiredField(hj, "keypoints", w, at), kNumHandKeypoints, w,
                                 at + ".keypoints");
    PixelBox bounds{std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
    for (int p = 0; p < kNumHandKeypoints; ++p) {
      h.keypoints[p].pixel = k[p].first;
      h.keypoints[p].score = k[p].second;
      if (k[p].second <= 0.0) continue;
      bounds = {std::min(bounds.x0, k[p].first.x()), std::min(bounds.y0, k[p].first.y()),
                std::max(bounds.x1, k[p].first.x()), std::max(bounds.y1, k[p].first.y())};
    }
    if (hj.contains("box")) {
      h.box = BoxField(hj["box"], w, at + ".box");
    } else if (bounds.IsValid()) {
      h.box = bounds;
    } else {
      BadJsonField(w, at, "no box and no detected keypoint");
    }
    d.hands.push_back(h);
  }
  const json& objects = RequiredField(j, "objects", w);
  if (!objects.is_array()) BadJsonField(w, "objects", "not an array");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string at = "objects[" + std::to_string(i) + "]";
    const json& oj = objects[i];
    ObjectDetection o;
    o.observation.class_name = String(RequiredField(oj, "class", w, at), w, at + ".class");
    o.observation.score = Score(RequiredField(oj, "score", w, at), w, at + ".score");
    o.observation.box = BoxField(RequiredField(oj, "box", w, at), w, at + ".box");
    if (oj.contains("track") && !oj["track"].is_null()) {
      const std::int64_t track = Integer(oj["track"], w, at + ".track");
      if (track < 0 || track > std::numeric_limits<int>::max()) {
        BadJsonField(w, at + ".track", "must be a non-negative integer");
      }
      o.observation.track = static_cast<int>(track);
    }
    if (oj.contains("keypoints") && !oj["keypoints"].is_null()) {
      const auto k = KeypointArray(oj["keypoints"], kNumBoxKeypoints, w, at + ".keypoints");
      std::vector<ObjectKeypoint> keypoints;
      for (const auto& [pixel, score] : k) keypoints.push_back({pixel, score});
      o.keypoints = std::move(keypoints);
    }
    d.objects.push_back(std::move(o));
  }
  return d;
}

DetectionsReader::DetectionsReader(const std::string& path) : file_(path), source_(path) {
  if (!file_) ThrowIo("cannot open the detections", {path}, "check the session folder");
}

std::optional<HandoverDetections> DetectionsReader::Next() {
  std::string line;
  while (std::getline(file_, line)) {
    ++line_;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    return ParseDetectionsLine(line, source_, line_);
  }
  return std::nullopt;
}

void WriteDetectionsJsonl(const std::filesystem::path& path,
                          const std::vector<HandoverDetections>& frames) {
  std::string text;
  for (const HandoverDetections& d : frames) text += DetectionsToJson(d) + "\n";
  WriteFileAtomic(path, text);
}

}  // namespace hoikit
