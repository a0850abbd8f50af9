#include "hoikit/io/benchmarks/fields_file.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "hoikit/core/error.h"
#include "hoikit/io/base/json_value.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"

namespace hoikit {

std::vector<FieldFrame> ReadFieldsJson(const std::string& path) {
  const nlohmann::json j = ParseJsonText(ReadNonEmptyFile(path), ErrorLocation(path));
  if (!j.is_object() || !j.contains("frames") || !j["frames"].is_array()) {
    ThrowBadInput("expected {\"frames\": [...]}", ErrorLocation(path));
  }
  std::vector<FieldFrame> out;
  for (std::size_t i = 0; i < j["frames"].size(); ++i) {
    const nlohmann::json& f = j["frames"][i];
    const std::string field = "frames[" + std::to_string(i) + "]";
    if (!f.contains("fields") || !f["fields"].is_object()) {
      ThrowBadInput("no fields", ErrorLocation(path, 0, field));
    }
    FieldFrame ff;
    const ErrorLocation at(path, 0, field);
    ff.frame = f.contains("frame")
                   ? static_cast<int>(JsonInteger(f["frame"], JsonKey(at, "frame")))
                   : static_cast<int>(i);
    for (const auto& [name, list] : f["fields"].items()) {
      const ErrorLocation list_at = JsonKey(JsonKey(at, "fields"), name);
      JsonArray(list, list_at);
      Eigen::VectorXd d(list.size());
      for (std::size_t k = 0; k < list.size(); ++k) {
        // null: a distance the writer could not compute.
        d[k] = list[k].is_null() ? std::numeric_limits<double>::quiet_NaN()
                                 : JsonDouble(list[k], JsonIndex(list_at, k));
      }
      ff.fields[name] = d;
    }
    out.push_back(std::move(ff));
  }
  if (out.empty()) ThrowBadInput("no frames", ErrorLocation(path));
  return out;
}

}  // namespace hoikit
