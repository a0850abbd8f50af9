#include "hoikit/handio/keypoints_jsonl.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"

namespace hoikit::handio {
namespace {

using nlohmann::json;

// Throws std::runtime_error with a message for the line report.
[[noreturn]] void Fail(const std::string& message) { throw std::runtime_error(message); }

double Finite(const json& value, const char* what) {
  if (!value.is_number()) Fail(std::string(what) + " is not a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) Fail(std::string(what) + " is not finite");
  return x;
}

HandDetection ParseHand(const json& hand) {
  if (!hand.is_object()) Fail("a hand is not an object");
  HandDetection detection;
  const auto side = hand.find("side");
  if (side == hand.end() || !side->is_string()) Fail("hand without \"side\"");
  const std::optional<HandSide> parsed = ParseHandSide(side->get<std::string>());
  if (!parsed) Fail("side '" + side->get<std::string>() + "' is not left or right");
  detection.side = *parsed;
  if (const auto score = hand.find("score"); score != hand.end()) {
    detection.score = Finite(*score, "score");
  }
  const auto keypoints = hand.find("keypoints");
  if (keypoints == hand.end() || !keypoints->is_array() ||
      keypoints->size() != kNumHandKeypoints) {
    Fail("\"keypoints\" is not an array of 21");
  }
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    const json& point = (*keypoints)[k];
    if (point.is_null()) continue;  // not detected
    if (!point.is_array() || point.size() < 2 || point.size() > 3) {
      Fail("keypoint " + std::to_string(k) + " is not [x, y, score]");
    }
    Keypoint2D& out = detection.keypoints[k];
    out.pixel = {Finite(point[0], "x"), Finite(point[1], "y")};
    out.score = point.size() == 3 ? Finite(point[2], "keypoint score") : 1.0;
  }
  if (const auto world = hand.find("world"); world != hand.end() && !world->is_null()) {
    if (!world->is_array() || world->size() != kNumHandKeypoints) {
      Fail("\"world\" is not an array of 21");
    }
    std::array<Eigen::Vector3d, kNumHandKeypoints> points;
    for (int k = 0; k < kNumHandKeypoints; ++k) {
      const json& p = (*world)[k];
      if (!p.is_array() || p.size() != 3) Fail("world point is not [x, y, z]");
      points[k] = {Finite(p[0], "x"), Finite(p[1], "y"), Finite(p[2], "z")};
    }
    detection.world = points;
  }
  return detection;
}

json Number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

KeypointStream ParseKeypointsJsonl(std::string_view text) {
  KeypointStream stream;
  std::size_t start = 0;
  int line_number = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    ++line_number;
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    try {
      const json object = json::parse(line);
      if (!object.is_object()) Fail("not a JSON object");
      KeypointFrame frame;
      const auto f = object.find("frame");
      if (f == object.end() || !f->is_number_integer()) Fail("no integer \"frame\"");
      frame.frame = f->get<std::int64_t>();
      if (const auto camera = object.find("camera"); camera != object.end()) {
        if (!camera->is_string()) Fail("\"camera\" is not a string");
        frame.camera = camera->get<std::string>();
      }
      const auto t = object.find("t");
      const bool has_time = t != object.end() && !t->is_null();
      if (has_time) frame.t = Finite(*t, "t");
      if (const auto hands = object.find("hands"); hands != object.end()) {
        if (!hands->is_array()) Fail("\"hands\" is not an array");
        for (const json& hand : *hands) frame.hands.push_back(ParseHand(hand));
      }
      stream.frames.push_back(std::move(frame));
      stream.has_time.push_back(has_time);
    } catch (const std::exception& e) {
      stream.skipped.push_back({line_number, e.what()});
    }
    if (end == text.size()) break;
  }
  return stream;
}

KeypointStream ReadKeypointsJsonl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowIo("cannot read keypoints", {path.string()});
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseKeypointsJsonl(buffer.str());
}

std::string KeypointFrameToJson(const KeypointFrame& frame, bool write_time) {
  json object;
  object["frame"] = frame.frame;
  if (!frame.camera.empty()) object["camera"] = frame.camera;
  if (write_time) object["t"] = Number(frame.t);
  json hands = json::array();
  for (const HandDetection& hand : frame.hands) {
    json h;
    h["side"] = std::string(HandSideName(hand.side));
    h["score"] = Number(hand.score);
    json points = json::array();
    for (const Keypoint2D& k : hand.keypoints) {
      points.push_back(k.score > 0.0 ? json::array({Number(k.pixel.x()),
                                                    Number(k.pixel.y()), Number(k.score)})
                                     : json::array({0.0, 0.0, 0.0}));
    }
    h["keypoints"] = std::move(points);
    if (hand.world) {
      json world = json::array();
      for (const Eigen::Vector3d& p : *hand.world) {
        world.push_back(json::array({Number(p.x()), Number(p.y()), Number(p.z())}));
      }
      h["world"] = std::move(world);
    }
    hands.push_back(std::move(h));
  }
  object["hands"] = std::move(hands);
  return object.dump();
}

void WriteKeypointsJsonl(const std::filesystem::path& path,
                         const std::vector<KeypointFrame>& frames, bool write_time) {
  std::string text;
  for (const KeypointFrame& frame : frames) {
    text += KeypointFrameToJson(frame, write_time);
    text += '\n';
  }
  WriteFileAtomic(path, text);
}

}  // namespace hoikit::handio
