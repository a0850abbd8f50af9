#include "hoikit/io/handover/truth_jsonl.h"

#include <sstream>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/handover/json_fields.h"

namespace hoikit {

using nlohmann::json;

std::string TruthToJson(const HandoverTruth& t) {
  json j = {{"frame", t.frame},
            {"t", t.t},
            {"state", std::string(HandoverStateName(t.state))},
            {"gate", std::string(GateDecisionName(t.gate))},
            {"target", t.target},
            {"hand_visible", t.hand_visible},
            {"palm_in_cam_m", t.palm_in_cam ? Vector3Json(*t.palm_in_cam) : json()},
            {"hand_object_distance_m", t.hand_object_distance_m},
            {"hand_object_gap_m", t.hand_object_gap_m}};
  j["objects"] = json::array();
  for (const TruthObject& o : t.objects) {
    j["objects"].push_back({{"id", o.id},
                            {"class", o.class_name},
                            {"box", BoxJson(o.box)},
                            {"visible", o.visible},
                            {"cam_from_object", PoseJson(o.cam_from_object)}});
  }
  return j.dump();
}

namespace {

GateDecision ParseGate(const std::string& name, const JsonWhere& w) {
  for (const GateDecision d :
       {GateDecision::kNoHand, GateDecision::kHandOnly, GateDecision::kHandObject}) {
    if (GateDecisionName(d) == name) return d;
  }
  BadJsonField(w, "gate", "must be no_hand, hand_only or hand_object");
}

HandoverTruth ParseTruthLine(const std::string& line, const JsonWhere& w) {
  const json j = ParseJsonLine(line, w);
  HandoverTruth t;
  t.frame = Integer(RequiredField(j, "frame", w), w, "frame");
  t.t = FiniteNumber(RequiredField(j, "t", w), w, "t");
  if (!ParseHandoverState(String(RequiredField(j, "state", w), w, "state"), &t.state)) {
    BadJsonField(w, "state", "not a handover state (idle, approach, grasp, offer, ...)");
  }
  t.gate = ParseGate(String(RequiredField(j, "gate", w), w, "gate"), w);
  t.target = static_cast<int>(Integer(RequiredField(j, "target", w), w, "target"));
  const json& visible = RequiredField(j, "hand_visible", w);
  if (!visible.is_boolean()) BadJsonField(w, "hand_visible", "must be true or false");
  t.hand_visible = visible.get<bool>();
  if (j.contains("palm_in_cam_m") && !j["palm_in_cam_m"].is_null()) {
    t.palm_in_cam = Vector3Field(j["palm_in_cam_m"], w, "palm_in_cam_m");
  }
  t.hand_object_distance_m =
      FiniteNumber(RequiredField(j, "hand_object_distance_m", w), w, "hand_object_distance_m");
  t.hand_object_gap_m =
      FiniteNumber(RequiredField(j, "hand_object_gap_m", w), w, "hand_object_gap_m");
  const json& objects = RequiredField(j, "objects", w);
  if (!objects.is_array()) BadJsonField(w, "objects", "not an array");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string at = "objects[" + std::to_string(i) + "]";
    TruthObject o;
    o.id = static_cast<int>(Integer(RequiredField(objects[i], "id", w, at), w, at + ".id"));
    o.class_name = String(RequiredField(objects[i], "class", w, at), w, at + ".class");
    o.box = BoxField(RequiredField(objects[i], "box", w, at), w, at + ".box");
    const json& v = RequiredField(objects[i], "visible", w, at);
    if (!v.is_boolean()) BadJsonField(w, at + ".visible", "must be true or false");
    o.visible = v.get<bool>();
    o.cam_from_object = PoseField(RequiredField(objects[i], "cam_from_object", w, at), w,
                                  at + ".cam_from_object");
    t.objects.push_back(std::move(o));
  }
  return t;
}

}  // namespace

std::vector<HandoverTruth> ReadTruthJsonl(const std::filesystem::path& path) {
  std::istringstream in(ReadWholeFile(path, "cannot read the ground truth"));
  std::vector<HandoverTruth> truth;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    truth.push_back(ParseTruthLine(line, {path.string(), number, "Handover session"}));
  }
  return truth;
}

void WriteTruthJsonl(const std::filesystem::path& path, const std::vector<HandoverTruth>& truth) {
  std::string text;
  for (const HandoverTruth& t : truth) text += TruthToJson(t) + "\n";
  WriteFileAtomic(path, text);
}

}  // namespace hoikit
