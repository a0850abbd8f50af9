#include "hoikit/io/hands/keypoints_jsonl.h"

#include <simdjson.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"

namespace hoikit {
namespace {

using nlohmann::json;

[[noreturn]] void Bad(const std::string& what, const std::string& source, int line,
                      const std::string& field) {
  ThrowBadInput(what, {source, line, field},
                "see docs/formats.md \"Keypoint JSON lines\"");
}

using simdjson::dom::element;

// The member `key` of `object`, if it has one.
std::optional<element> Member(const simdjson::dom::object& object, std::string_view key) {
  element value;
  if (object.at_key(key).get(value)) return std::nullopt;
  return value;
}

double Number(const element& v, const std::string& source, int line,
              const std::string& field) {
  double x = 0.0;
  if (!v.is_number() || v.get_double().get(x)) Bad("not a number", source, line, field);
  if (!std::isfinite(x)) Bad("not a finite number", source, line, field);
  return x;
}

// The optional string member `key` ("" when absent).
std::string String(const simdjson::dom::object& object, const std::string& key,
                   const std::string& source, int line) {
  const std::optional<element> value = Member(object, key);
  if (!value) return {};
  std::string_view text;
  if (value->get(text)) Bad("not a string", source, line, key);
  return std::string(text);
}

// `x` when finite; otherwise the writer's bug, refused (JSON has no NaN: nlohmann
// would write null).
double Finite(double x, const KeypointFrame& frame, const char* field) {
  if (!std::isfinite(x)) {
    throw Error(ErrorKind::kInternal, "refusing to write a non-finite " +
                                          std::string(field) + " (frame " +
                                          std::to_string(frame.frame) + ")");
  }
  return x;
}

}  // namespace

std::string KeypointFrameToJson(const KeypointFrame& frame, bool write_time) {
  json j;
  j["frame"] = frame.frame;
  if (!frame.camera.empty()) j["camera"] = frame.camera;
  if (write_time) j["t"] = Finite(frame.t, frame, "time");
  if (!frame.image.empty()) j["image"] = frame.image;
  j["hands"] = json::array();
  for (const HandDetection& h : frame.hands) {
    json hj;
    hj["side"] = std::string(HandSideName(h.side));
    hj["score"] = Finite(h.score, frame, "hand score");
    hj["keypoints"] = json::array();
    for (const Keypoint2D& k : h.keypoints) {
      hj["keypoints"].push_back({Finite(k.pixel.x(), frame, "keypoint pixel"),
                                 Finite(k.pixel.y(), frame, "keypoint pixel"),
                                 Finite(k.score, frame, "keypoint score")});
    }
    if (h.world) {
      hj["world"] = json::array();
      for (const Eigen::Vector3d& w : *h.world)
        hj["world"].push_back({Finite(w.x(), frame, "world landmark"),
                               Finite(w.y(), frame, "world landmark"),
                               Finite(w.z(), frame, "world landmark")});
    }
    j["hands"].push_back(std::move(hj));
  }
  return j.dump();
}

// Parsed with simdjson's DOM API (libsimdjson-dev): the whole line is validated, as
// with any JSON parser, at ~8x nlohmann's speed (bench/keypoints_jsonl_bench.cc).
KeypointFrame ParseKeypointLine(std::string_view line, const std::string& source,
                                int line_number, bool* has_time) {
  thread_local simdjson::dom::parser parser;
  thread_local std::vector<char> padded;
  padded.resize(line.size() + simdjson::SIMDJSON_PADDING);
  std::copy(line.begin(), line.end(), padded.begin());
  element root;
  simdjson::dom::object j;
  if (parser.parse(padded.data(), line.size(), false).get(root) || root.get(j)) {
    Bad("not a JSON object", source, line_number, "");
  }
  KeypointFrame frame;
  const std::optional<element> frame_number = Member(j, "frame");
  if (!frame_number || frame_number->get_int64().get(frame.frame)) {
    Bad("missing or non-integer", source, line_number, "frame");
  }
  frame.camera = String(j, "camera", source, line_number);
  frame.image = String(j, "image", source, line_number);
  const std::optional<element> t = Member(j, "t");
  const bool timed = t && !t->is_null();
  if (timed) frame.t = Number(*t, source, line_number, "t");
  if (has_time) *has_time = timed;
  simdjson::dom::array hands;
  const std::optional<element> hands_value = Member(j, "hands");
  if (!hands_value || hands_value->get(hands)) {
    Bad("missing or not an array", source, line_number, "hands");
  }
  std::size_t h = 0;
  for (const element hand : hands) {
    const std::string at = "hands[" + std::to_string(h++) + "]";
    simdjson::dom::object hj;
    if (hand.get(hj)) Bad("not an object", source, line_number, at);
    HandDetection det;
    if (const std::optional<element> side_value = Member(hj, "side")) {
      std::string_view name;
      const auto side =
          side_value->get(name) ? std::nullopt : ParseHandSide(std::string(name));
      if (!side) Bad("must be \"left\" or \"right\"", source, line_number, at + ".side");
      det.side = *side;
    }
    const std::optional<element> score = Member(hj, "score");
    det.score = score ? Number(*score, source, line_number, at + ".score") : 1.0;
    if (det.score < 0 || det.score > 1)
      Bad("outside [0, 1]", source, line_number, at + ".score");
    simdjson::dom::array keypoints;
    const std::optional<element> keypoints_value = Member(hj, "keypoints");
    if (!keypoints_value || keypoints_value->get(keypoints) ||
        keypoints.size() != kNumHandKeypoints) {
      Bad("must be an array of 21 [x, y, score]", source, line_number, at + ".keypoints");
    }
    int i = 0;
    for (const element k : keypoints) {
      const std::string field = at + ".keypoints[" + std::to_string(i) + "]";
      if (k.is_null()) {  // not detected: score 0
        ++i;
        continue;
      }
      simdjson::dom::array xys;
      if (k.get(xys) || xys.size() < 2 || xys.size() > 3) {
        Bad("must be [x, y] or [x, y, score]", source, line_number, field);
      }
      double v[3];
      int n = 0;
      for (const element c : xys) {
        v[n] = Number(c, source, line_number,
                      field + (n == 0   ? ".x"
                               : n == 1 ? ".y"
                                        : ".score"));
        ++n;
      }
      const double x = v[0], y = v[1];
      // The image's top-left edge is at (-0.5, -0.5) in OpenCV's pixel-centre convention.
      if (x < -0.5 || y < -0.5) {
        Bad("negative pixel coordinate (left of or above the image)", source, line_number,
            field);
      }
      det.keypoints[i].pixel = {x, y};
      det.keypoints[i].score = n == 3 ? v[2] : det.score;
      if (det.keypoints[i].score < 0 || det.keypoints[i].score > 1) {
        Bad("score outside [0, 1]", source, line_number, field);
      }
      ++i;
    }
    const std::optional<element> world_value = Member(hj, "world");
    if (world_value && !world_value->is_null()) {
      simdjson::dom::array world_list;
      if (world_value->get(world_list) || world_list.size() != kNumHandKeypoints) {
        Bad("must be an array of 21 [x, y, z]", source, line_number, at + ".world");
      }
      std::array<Eigen::Vector3d, kNumHandKeypoints> w;
      int p = 0;
      for (const element point : world_list) {
        const std::string field = at + ".world[" + std::to_string(p) + "]";
        simdjson::dom::array xyz;
        if (point.get(xyz) || xyz.size() != 3)
          Bad("must be [x, y, z]", source, line_number, field);
        int c = 0;
        for (const element value : xyz)
          w[p][c++] = Number(value, source, line_number, field);
        ++p;
      }
      det.world = w;
    }
    frame.hands.push_back(det);
  }
  return frame;
}

std::optional<KeypointFrame> KeypointLineReader::Next(bool* has_time) {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    return ParseKeypointLine(line, source_, line_, has_time);
  }
  return std::nullopt;
}

namespace {

std::istream& OpenOrStdin(const std::string& path, std::ifstream& file) {
  if (path == "-") return std::cin;
  file.open(path, std::ios::binary);
  if (!file) ThrowCannotRead(path, "cannot read keypoints");
  return file;
}

}  // namespace

KeypointStream::KeypointStream(const std::string& path)
    : reader_(OpenOrStdin(path, file_), path == "-" ? "stdin" : path) {}

KeypointFile ReadKeypointsJsonl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowCannotRead(path, "cannot read keypoints");
  KeypointFile file;
  KeypointLineReader reader(in, path.string());
  while (true) {
    bool timed = false;
    try {
      std::optional<KeypointFrame> frame = reader.Next(&timed);
      if (!frame) break;
      file.frames.push_back(std::move(*frame));
      file.has_time.push_back(timed);
    } catch (const Error& e) {
      const std::string& field = e.where().field;
      file.skipped.push_back(
          {e.where().line, field.empty() ? e.message() : field + ": " + e.message()});
    }
  }
  return file;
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

}  // namespace hoikit
