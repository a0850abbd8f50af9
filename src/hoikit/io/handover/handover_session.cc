#include "hoikit/io/handover/handover_session.h"

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/handover/json_fields.h"

namespace hoikit {

using nlohmann::json;

void WriteHandoverSession(const std::filesystem::path& dir, const HandoverSessionFiles& f) {
  json j = {{"format", "hoikit-handover"}, {"version", 1},       {"seed", f.seed},
            {"fps", f.fps},                {"camera", f.camera}, {"objects", f.objects}};
  j["zone"] = {{"min_m", Vector3Json(f.zone.min_m)}, {"max_m", Vector3Json(f.zone.max_m)}};
  j["sequences"] = json::array();
  for (const HandoverSequenceFiles& s : f.sequences) {
    j["sequences"].push_back({{"name", s.name},
                              {"frames", s.frames},
                              {"detections", s.detections},
                              {"depth", s.depth},
                              {"robot", s.robot},
                              {"truth", s.truth}});
  }
  WriteFileAtomic(dir / kHandoverSessionFile, j.dump(2) + "\n");
}

namespace {

std::string RelativePath(const json& j, const char* key, const JsonWhere& w,
                         const std::string& at, bool optional) {
  const std::string field = at.empty() ? key : at + "." + key;
  if (optional && (!j.contains(key) || j[key].is_null())) return {};
  const std::string path = String(RequiredField(j, key, w, at), w, field);
  const std::filesystem::path p(path);
  if (p.is_absolute() || path.find("..") != std::string::npos) {
    BadJsonField(w, field, "must be a path inside the session folder");
  }
  return path;
}

}  // namespace

HandoverSessionFiles ReadHandoverSession(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kHandoverSessionFile;
  const std::string text =
      ReadWholeFile(path, "not a handover session (no handover.json)",
                    "write one with hoikit simulate handover, see docs/handover.md");
  const JsonWhere w{path.string(), 0, "Handover session"};
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) BadJsonField(w, "", "not a JSON object");
  if (String(RequiredField(j, "format", w), w, "format") != "hoikit-handover") {
    BadJsonField(w, "format", "must be \"hoikit-handover\"");
  }
  if (Integer(RequiredField(j, "version", w), w, "version") != 1) {
    BadJsonField(w, "version", "unsupported version (this hoikit reads 1)");
  }
  HandoverSessionFiles f;
  f.seed = static_cast<std::uint64_t>(Integer(RequiredField(j, "seed", w), w, "seed"));
  f.fps = FiniteNumber(RequiredField(j, "fps", w), w, "fps");
  if (!(f.fps > 0.0)) BadJsonField(w, "fps", "must be positive");
  f.camera = RelativePath(j, "camera", w, "", false);
  f.objects = RelativePath(j, "objects", w, "", false);
  const json& zone = RequiredField(j, "zone", w);
  f.zone.min_m = Vector3Field(RequiredField(zone, "min_m", w, "zone"), w, "zone.min_m");
  f.zone.max_m = Vector3Field(RequiredField(zone, "max_m", w, "zone"), w, "zone.max_m");
  if (!(f.zone.max_m.array() > f.zone.min_m.array()).all()) {
    BadJsonField(w, "zone", "max_m must exceed min_m on every axis");
  }
  const json& sequences = RequiredField(j, "sequences", w);
  if (!sequences.is_array() || sequences.empty()) {
    BadJsonField(w, "sequences", "must be a non-empty array");
  }
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const std::string at = "sequences[" + std::to_string(i) + "]";
    const json& s = sequences[i];
    HandoverSequenceFiles seq;
    seq.name = String(RequiredField(s, "name", w, at), w, at + ".name");
    seq.frames = static_cast<int>(Integer(RequiredField(s, "frames", w, at), w, at + ".frames"));
    seq.detections = RelativePath(s, "detections", w, at, false);
    seq.depth = RelativePath(s, "depth", w, at, true);
    seq.robot = RelativePath(s, "robot", w, at, true);
    seq.truth = RelativePath(s, "truth", w, at, true);
    f.sequences.push_back(std::move(seq));
  }
  return f;
}

}  // namespace hoikit
