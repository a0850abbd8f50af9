#include "hoikit/io/handover/robot_jsonl.h"

#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/handover/json_fields.h"

namespace hoikit {

using nlohmann::json;

std::string RobotSampleToJson(const RobotSample& s) {
  json j = {{"frame", s.frame}, {"t", s.t}};
  j["gripper_in_cam_m"] = s.gripper_in_cam ? Vector3Json(*s.gripper_in_cam) : json();
  j["contact"] = s.contact ? json(*s.contact) : json();
  return j.dump();
}

RobotSample ParseRobotLine(std::string_view line, const std::string& source, int line_number) {
  const JsonWhere w{source, line_number, "Handover session"};
  const json j = ParseJsonLine(line, w);
  RobotSample s;
  s.frame = Integer(RequiredField(j, "frame", w), w, "frame");
  s.t = FiniteNumber(RequiredField(j, "t", w), w, "t");
  if (j.contains("gripper_in_cam_m") && !j["gripper_in_cam_m"].is_null()) {
    s.gripper_in_cam = Vector3Field(j["gripper_in_cam_m"], w, "gripper_in_cam_m");
  }
  if (j.contains("contact") && !j["contact"].is_null()) {
    if (!j["contact"].is_boolean()) BadJsonField(w, "contact", "must be true, false or null");
    s.contact = j["contact"].get<bool>();
  }
  return s;
}

RobotStream ReadRobotJsonl(const std::filesystem::path& path) {
  std::istringstream in(ReadWholeFile(path, "cannot read the robot stream"));
  RobotStream stream;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      RobotSample s = ParseRobotLine(line, path.string(), number);
      stream.by_frame[s.frame] = s;
    } catch (const Error& e) {
      stream.skipped.push_back({number, FormatError(e)});
    }
  }
  return stream;
}

void WriteRobotJsonl(const std::filesystem::path& path, const std::vector<RobotSample>& samples) {
  std::string text;
  for (const RobotSample& s : samples) text += RobotSampleToJson(s) + "\n";
  WriteFileAtomic(path, text);
}

}  // namespace hoikit
