#include "hoikit/io/benchmarks/eval_hand_files.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/io/base/json_stream.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json ParseJson(const std::string& path) {
  std::string text = ReadNonEmptyFile(path);
  ReplacePythonNonFiniteTokens(&text);
  return ParseJsonText(text, ErrorLocation(path));
}

double Number(const json& v, const std::string& path, const std::string& field) {
  if (v.is_null()) return kNaN;
  if (!v.is_number()) ThrowBadInput("expected a number", ErrorLocation(path, 0, field));
  return v.get<double>();
}

Eigen::Matrix3Xd Points(const json& list, const std::string& path,
                        const std::string& field) {
  if (!list.is_array()) {
    ThrowBadInput("expected a list of [x, y, z]", ErrorLocation(path, 0, field));
  }
  Eigen::Matrix3Xd p(3, list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& xyz = list[i];
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!xyz.is_array() || xyz.size() != 3) {
      ThrowBadInput("expected [x, y, z]", ErrorLocation(path, 0, f));
    }
    for (int k = 0; k < 3; ++k) p(k, i) = Number(xyz[k], path, f);
  }
  return p;
}

// The list of frames of points at the stream's current value; `field` is its key path.
std::vector<Eigen::Matrix3Xd> FrameList(JsonListStream& in, const std::string& field) {
  const ErrorLocation where(in.path(), 0, field);
  if (!in.EnterList()) ThrowBadInput("expected a list of frames", where);
  std::vector<Eigen::Matrix3Xd> frames;
  while (in.NextElement(where))
    frames.push_back(in.Points(JsonIndex(where, frames.size())));
  return frames;
}

}  // namespace

std::string ReadNonEmptyFile(const std::string& path) {
  std::string text = ReadWholeFile(path, "cannot open the file");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    ThrowBadInput("the file is empty", ErrorLocation(path));
  }
  return text;
}

std::vector<HandFrame> JoinFrames(std::vector<Eigen::Matrix3Xd>&& keypoints,
                                  std::vector<Eigen::Matrix3Xd>&& vertices,
                                  const std::string& what) {
  if (!vertices.empty() && keypoints.size() != vertices.size()) {
    ThrowBadInput(what + ": " + std::to_string(keypoints.size()) +
                  " keypoint frames but " + std::to_string(vertices.size()) +
                  " vertex frames");
  }
  std::vector<HandFrame> frames(keypoints.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].keypoints = std::move(keypoints[i]);
    frames[i].vertices =
        vertices.empty() ? Eigen::Matrix3Xd(3, 0) : std::move(vertices[i]);
  }
  keypoints.clear();
  vertices.clear();
  return frames;
}

std::vector<HandFrame> JoinFrames(const std::vector<Eigen::Matrix3Xd>& keypoints,
                                  const std::vector<Eigen::Matrix3Xd>& vertices,
                                  const std::string& what) {
  return JoinFrames(std::vector<Eigen::Matrix3Xd>(keypoints),
                    std::vector<Eigen::Matrix3Xd>(vertices), what);
}

std::vector<HandFrame> ReadPredJson(const std::string& path) {
  JsonListStream in(path);
  const ErrorLocation file(path);
  const std::string shape = "expected [keypoint lists, vertex lists] (pred.json)";
  if (!in.EnterList() || !in.NextElement(file)) ThrowBadInput(shape, file);
  std::vector<Eigen::Matrix3Xd> xyz = FrameList(in, "[0]");
  if (!in.NextElement(file)) ThrowBadInput(shape, file);
  std::vector<Eigen::Matrix3Xd> verts = FrameList(in, "[1]");
  if (in.NextElement(file)) ThrowBadInput(shape, file);
  in.ExpectEnd();
  if (xyz.empty()) ThrowBadInput("no frames", file);
  return JoinFrames(std::move(xyz), std::move(verts), path);
}

std::vector<Eigen::Matrix3Xd> ReadPointListsJson(const std::string& path) {
  JsonListStream in(path);
  std::vector<Eigen::Matrix3Xd> frames = FrameList(in, "");
  in.ExpectEnd();
  if (frames.empty()) ThrowBadInput("no frames", ErrorLocation(path));
  return frames;
}

void Ho3dToHoikit(std::vector<HandFrame>* frames) {
  const Eigen::Vector3d gl_to_cv(1.0, -1.0, -1.0);
  for (HandFrame& f : *frames) {
    if (f.keypoints.cols() == 21) {
      Eigen::Matrix3Xd k(3, 21);
      for (int j = 0; j < 21; ++j) k.col(j) = f.keypoints.col(kHo3dJointForHoikit[j]);
      f.keypoints = k;
    }
    f.keypoints = gl_to_cv.asDiagonal() * f.keypoints;
    f.vertices = gl_to_cv.asDiagonal() * f.vertices;
  }
}

DexYcbResults ReadDexYcbText(const std::string& path) {
  std::istringstream in(ReadNonEmptyFile(path));
  DexYcbResults r;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<double> values;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        values.push_back(std::stod(cell, &used));
      } catch (const std::exception&) {
        ThrowBadInput(
            "not a number: '" + cell + "'",
            ErrorLocation(path, line_no, "value " + std::to_string(values.size())));
      }
    }
    if (values.size() != 64) {
      ThrowBadInput("expected 64 comma-separated values (image id, 21 x 3 mm), found " +
                        std::to_string(values.size()),
                    ErrorLocation(path, line_no));
    }
    if (!(values[0] >= 0 && values[0] <= std::numeric_limits<int>::max()) ||
        values[0] != std::floor(values[0])) {
      ThrowBadInput("the image id must be a non-negative integer",
                    ErrorLocation(path, line_no, "value 0"));
    }
    r.image_ids.push_back(static_cast<int>(values[0]));
    Eigen::Matrix3Xd k(3, 21);
    for (int j = 0; j < 21; ++j) {
      for (int c = 0; c < 3; ++c) k(c, j) = values[1 + 3 * j + c] / 1000.0;
    }
    r.keypoints.push_back(k);
  }
  if (r.image_ids.empty()) ThrowBadInput("no result lines", ErrorLocation(path));
  return r;
}

std::vector<HandFrame> ReadHoikitHandJson(const std::string& path) {
  const json j = ParseJson(path);
  if (!j.is_object() || !j.contains("frames") || !j["frames"].is_array()) {
    ThrowBadInput("expected {\"frames\": [...]}", ErrorLocation(path));
  }
  std::vector<HandFrame> frames;
  for (std::size_t i = 0; i < j["frames"].size(); ++i) {
    const json& f = j["frames"][i];
    const std::string field = "frames[" + std::to_string(i) + "]";
    if (!f.contains("keypoints"))
      ThrowBadInput("no keypoints", ErrorLocation(path, 0, field));
    HandFrame h;
    h.keypoints = Points(f["keypoints"], path, field + ".keypoints");
    h.vertices = f.contains("vertices") ? Points(f["vertices"], path, field + ".vertices")
                                        : Eigen::Matrix3Xd(3, 0);
    frames.push_back(std::move(h));
  }
  if (frames.empty()) ThrowBadInput("no frames", ErrorLocation(path));
  return frames;
}

}  // namespace hoikit
