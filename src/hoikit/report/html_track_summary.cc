#include "hoikit/report/html_track_summary.h"

#include <cmath>

#include "hoikit/io/base/json_value.h"
#include "hoikit/io/base/whole_file.h"

namespace hoikit {
namespace {

double Number(const nlohmann::json& object, const std::string& key,
              const ErrorLocation& where) {
  return JsonDouble(JsonMember(object, key, where), JsonKey(where, key));
}

int Integer(const nlohmann::json& object, const std::string& key,
            const ErrorLocation& where) {
  return static_cast<int>(JsonInteger(JsonMember(object, key, where), JsonKey(where, key)));
}

ErrorTableRow ReadRow(const nlohmann::json& row, const ErrorLocation& where) {
  ErrorTableRow r;
  r.camera = JsonString(JsonMember(row, "camera", where), JsonKey(where, "camera"));
  r.stats.mean_px = Number(row, "mean_px", where);
  r.stats.std_px = Number(row, "std_px", where);
  r.stats.median_px = Number(row, "median_px", where);
  r.stats.rms_px = Number(row, "rms_px", where);
  r.stats.max_px = Number(row, "max_px", where);
  r.stats.count = Integer(row, "num_corners", where);
  r.num_markers = Integer(row, "num_markers", where);
  return r;
}

ErrorDirection ReadDirection(const nlohmann::json& dir, const ErrorLocation& where) {
  ErrorDirection d;
  d.count = Integer(dir, "count", where);
  const ErrorLocation bias_at = JsonKey(where, "bias_px");
  const nlohmann::json& bias = JsonArray(JsonMember(dir, "bias_px", where), bias_at, 2);
  for (int k = 0; k < 2; ++k) d.mean_px[k] = JsonDouble(bias[k], JsonIndex(bias_at, k));
  const ErrorLocation ell_at = JsonKey(where, "ellipse_1sigma");
  const nlohmann::json& ellipse = JsonMember(dir, "ellipse_1sigma", where);
  d.sigma_major_px = Number(ellipse, "major_px", ell_at);
  d.sigma_minor_px = Number(ellipse, "minor_px", ell_at);
  d.major_angle_rad = Number(ellipse, "major_angle_deg", ell_at) * M_PI / 180.0;
  return d;
}

RigidGraspFigures ReadRigidGrasp(const std::string& finger, const nlohmann::json& g,
                                 const ErrorLocation& where) {
  RigidGraspFigures f;
  f.finger = finger;
  f.rigid = JsonBool(JsonMember(g, "rigid", where), JsonKey(where, "rigid"));
  f.ok = JsonBool(JsonMember(g, "ok", where), JsonKey(where, "ok"));
  f.steps_used = Integer(g, "steps_used", where);
  f.steps_compared = Integer(g, "steps_compared", where);
  // A check that could not run has no deviations.
  if (g.contains("rot_dev_deg_max")) {
    f.reproj_rms_px = Number(g, "reproj_rms_px", where);
    f.rot_dev_deg_max = Number(g, "rot_dev_deg_max", where);
    f.rot_dev_deg_rms = Number(g, "rot_dev_deg_rms", where);
    f.trans_dev_mm_max = Number(g, "trans_dev_mm_max", where);
    f.trans_dev_mm_rms = Number(g, "trans_dev_mm_rms", where);
  }
  return f;
}

}  // namespace

TrackSummaryFigures ReadTrackSummaryFigures(const std::filesystem::path& path) {
  const ErrorLocation file{path.string()};
  const nlohmann::json doc = ParseJsonText(ReadWholeFile(path), file);
  TrackSummaryFigures out;
  out.steps_total = Integer(doc, "steps_total", file);
  const ErrorLocation tables_at = JsonKey(file, "tables");
  const nlohmann::json& tables = JsonArray(JsonMember(doc, "tables", file), tables_at);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const ErrorLocation at = JsonIndex(tables_at, i);
    BodyErrorTable& t = out.tables.emplace_back();
    t.body = JsonString(JsonMember(tables[i], "body", at), JsonKey(at, "body"));
    const ErrorLocation rows_at = JsonKey(at, "rows");
    const nlohmann::json& rows = JsonArray(JsonMember(tables[i], "rows", at), rows_at);
    for (std::size_t r = 0; r < rows.size(); ++r)
      t.rows.push_back(ReadRow(rows[r], JsonIndex(rows_at, r)));
    if (tables[i].contains("error_direction")) {
      t.direction = ReadDirection(tables[i]["error_direction"],
                                  JsonKey(at, "error_direction"));
    }
  }
  if (doc.contains("fingertips")) {
    const ErrorLocation at = JsonKey(file, "fingertips");
    for (const auto& [finger, figures] : JsonObject(doc["fingertips"], at).items()) {
      const ErrorLocation finger_at = JsonKey(at, finger);
      if (!JsonObject(figures, finger_at).contains("rigid_grasp")) continue;
      out.rigid_grasp.push_back(
          ReadRigidGrasp(finger, figures["rigid_grasp"], JsonKey(finger_at, "rigid_grasp")));
    }
  }
  return out;
}

}  // namespace hoikit
