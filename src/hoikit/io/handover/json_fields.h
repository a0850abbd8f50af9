// Reading and writing the typed fields of the handover JSON-lines formats
// (detections, robot, ground truth, results): each reader names the source, line and
// field of a bad value ("detections/seq000.jsonl:12: objects[1].box: not a finite
// number"), with a hint pointing at docs/handover.md.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/interaction/pixel_box.h"

namespace hoikit {

struct JsonWhere {
  std::string source;  // file name
  int line = 0;        // 1-based
  std::string format;  // the docs/handover.md section, for the hint
};

[[noreturn]] void BadJsonField(const JsonWhere& where, const std::string& field,
                               const std::string& what);

// A JSON object parsed from one line; not an object: Error naming the line.
nlohmann::json ParseJsonLine(std::string_view line, const JsonWhere& where);

const nlohmann::json& RequiredField(const nlohmann::json& j, const char* key,
                                    const JsonWhere& where, const std::string& at = {});
double FiniteNumber(const nlohmann::json& v, const JsonWhere& where,
                    const std::string& field);
std::int64_t Integer(const nlohmann::json& v, const JsonWhere& where,
                     const std::string& field);
std::string String(const nlohmann::json& v, const JsonWhere& where,
                   const std::string& field);
// [x0, y0, x1, y1], finite, x1 >= x0, y1 >= y0.
PixelBox BoxField(const nlohmann::json& v, const JsonWhere& where,
                  const std::string& field);
Eigen::Vector3d Vector3Field(const nlohmann::json& v, const JsonWhere& where,
                             const std::string& field);
// A 4×4 row-major nested array [[r00, r01, r02, t0], ..., [0, 0, 0, 1]].
Rigid3d PoseField(const nlohmann::json& v, const JsonWhere& where,
                  const std::string& field);

nlohmann::json BoxJson(const PixelBox& box);
nlohmann::json Vector3Json(const Eigen::Vector3d& v);
nlohmann::json PoseJson(const Rigid3d& pose);

}  // namespace hoikit
