#include "hoikit/io/hands/keypoints_jsonl.h"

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

double Number(const json& v, const std::string& source, int line,
              const std::string& field) {
  if (!v.is_number()) Bad("not a number", source, line, field);
  const double x = v.get<double>();
  if (!std::isfinite(x)) Bad("not a finite number", source, line, field);
  return x;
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

KeypointFrame ParseKeypointLine(std::string_view line, const std::string& source,
                                int line_number, bool* has_time) {
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    Bad("not a JSON object", source, line_number, "");
  }
  KeypointFrame frame;
  if (!j.contains("frame") || !j["frame"].is_number_integer()) {
    Bad("missing or non-integer", source, line_number, "frame");
  }
  frame.frame = j["frame"].get<std::int64_t>();
  if (j.contains("camera")) {
    if (!j["camera"].is_string()) Bad("not a string", source, line_number, "camera");
    frame.camera = j["camera"].get<std::string>();
  }
  if (j.contains("image")) {
    if (!j["image"].is_string()) Bad("not a string", source, line_number, "image");
    frame.image = j["image"].get<std::string>();
  }
  const bool timed = j.contains("t") && !j["t"].is_null();
  if (timed) frame.t = Number(j["t"], source, line_number, "t");
  if (has_time) *has_time = timed;
  if (!j.contains("hands") || !j["hands"].is_array()) {
    Bad("missing or not an array", source, line_number, "hands");
  }
  for (std::size_t h = 0; h < j["hands"].size(); ++h) {
    const json& hj = j["hands"][h];
    const std::string at = "hands[" + std::to_string(h) + "]";
    if (!hj.is_object()) Bad("not an object", source, line_number, at);
    HandDetection det;
    if (hj.contains("side")) {
      const auto side = hj["side"].is_string()
                            ? ParseHandSide(hj["side"].get<std::string>())
                            : std::nullopt;
      if (!side) Bad("must be \"left\" or \"right\"", source, line_number, at + ".side");
      det.side = *side;
    }
    det.score = hj.contains("score")
                    ? Number(hj["score"], source, line_number, at + ".score")
                    : 1.0;
    if (det.score < 0 || det.score > 1)
      Bad("outside [0, 1]", source, line_number, at + ".score");
    if (!hj.contains("keypoints") || !hj["keypoints"].is_array() ||
        hj["keypoints"].size() != kNumHandKeypoints) {
      Bad("must be an array of 21 [x, y, score]", source, line_number, at + ".keypoints");
    }
    for (int i = 0; i < kNumHandKeypoints; ++i) {
      const json& k = hj["keypoints"][i];
      const std::string field = at + ".keypoints[" + std::to_string(i) + "]";
      if (k.is_null()) continue;  // not detected: score 0
      if (!k.is_array() || k.size() < 2 || k.size() > 3) {
        Bad("must be [x, y] or [x, y, score]", source, line_number, field);
      }
      const double x = Number(k[0], source, line_number, field + ".x");
      const double y = Number(k[1], source, line_number, field + ".y");
      // The image's top-left edge is at (-0.5, -0.5) in OpenCV's pixel-centre convention.
      if (x < -0.5 || y < -0.5) {
        Bad("negative pixel coordinate (left of or above the image)", source, line_number,
            field);
      }
      det.keypoints[i].pixel = {x, y};
      det.keypoints[i].score =
          k.size() == 3 ? Number(k[2], source, line_number, field + ".score") : det.score;
      if (det.keypoints[i].score < 0 || det.keypoints[i].score > 1) {
        Bad("score outside [0, 1]", source, line_number, field);
      }
    }
    if (hj.contains("world") && !hj["world"].is_null()) {
      if (!hj["world"].is_array() || hj["world"].size() != kNumHandKeypoints) {
        Bad("must be an array of 21 [x, y, z]", source, line_number, at + ".world");
      }
      std::array<Eigen::Vector3d, kNumHandKeypoints> w;
      for (int i = 0; i < kNumHandKeypoints; ++i) {
        const json& p = hj["world"][i];
        const std::string field = at + ".world[" + std::to_string(i) + "]";
        if (!p.is_array() || p.size() != 3)
          Bad("must be [x, y, z]", source, line_number, field);
        for (int c = 0; c < 3; ++c) w[i][c] = Number(p[c], source, line_number, field);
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
