#include "hoikit/io/handover/json_fields.h"

#include <cmath>

#include "hoikit/core/error.h"

namespace hoikit {

using nlohmann::json;

void BadJsonField(const JsonWhere& where, const std::string& field,
                  const std::string& what) {
  ThrowBadInput(what, {where.source, where.line, field},
                "see docs/handover.md \"" + where.format + "\"");
}

json ParseJsonLine(std::string_view line, const JsonWhere& where) {
  json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) BadJsonField(where, "", "not a JSON object");
  return j;
}

const json& RequiredField(const json& j, const char* key, const JsonWhere& where,
                          const std::string& at) {
  const std::string field = at.empty() ? std::string(key) : at + "." + key;
  if (!j.is_object() || !j.contains(key)) BadJsonField(where, field, "missing");
  return j[key];
}

double FiniteNumber(const json& v, const JsonWhere& where, const std::string& field) {
  if (!v.is_number()) BadJsonField(where, field, "not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) BadJsonField(where, field, "not a finite number");
  return x;
}

std::int64_t Integer(const json& v, const JsonWhere& where, const std::string& field) {
  if (!v.is_number_integer()) BadJsonField(where, field, "not an integer");
  return v.get<std::int64_t>();
}

std::string String(const json& v, const JsonWhere& where, const std::string& field) {
  if (!v.is_string()) BadJsonField(where, field, "not a string");
  return v.get<std::string>();
}

PixelBox BoxField(const json& v, const JsonWhere& where, const std::string& field) {
  if (!v.is_array() || v.size() != 4) {
    BadJsonField(where, field, "must be [x0, y0, x1, y1] (pixels)");
  }
  PixelBox box{FiniteNumber(v[0], where, field), FiniteNumber(v[1], where, field),
               FiniteNumber(v[2], where, field), FiniteNumber(v[3], where, field)};
  if (!box.IsValid()) BadJsonField(where, field, "corners out of order (x1 < x0 or y1 < y0)");
  return box;
}

Eigen::Vector3d Vector3Field(const json& v, const JsonWhere& where,
                             const std::string& field) {
  if (!v.is_array() || v.size() != 3) BadJsonField(where, field, "must be [x, y, z]");
  return {FiniteNumber(v[0], where, field), FiniteNumber(v[1], where, field),
          FiniteNumber(v[2], where, field)};
}

Rigid3d PoseField(const json& v, const JsonWhere& where, const std::string& field) {
  if (!v.is_array() || v.size() != 4) BadJsonField(where, field, "must be a 4x4 matrix");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    if (!v[r].is_array() || v[r].size() != 4) {
      BadJsonField(where, field, "must be a 4x4 matrix");
    }
    for (int c = 0; c < 4; ++c) m(r, c) = FiniteNumber(v[r][c], where, field);
  }
  return Rigid3d::FromMatrix(m);
}

json BoxJson(const PixelBox& box) { return json::array({box.x0, box.y0, box.x1, box.y1}); }

json Vector3Json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json PoseJson(const Rigid3d& pose) {
  const Eigen::Matrix4d m = pose.ToMatrix4();
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2), m(r, 3)}));
  }
  return rows;
}

}  // namespace hoikit
