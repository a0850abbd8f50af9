#include "hoikit/report/interaction_report.h"

#include <string>

#include "hoikit/report/report_values.h"

namespace hoikit {

void PrintInteractionFields(const InteractionFieldsSummary& summary, FILE* out) {
  std::fprintf(out, "Interaction fields (seed 003 §A) over %d frames; vertices:",
               summary.frames);
  for (const auto& [letter, n] : summary.vertices) std::fprintf(out, " %c %d", letter, n);
  std::fprintf(out, "\n%-6s %10s %10s\n", "field", "mean mm", "min mm");
  for (const auto& [name, mean] : summary.mean_m) {
    std::fprintf(out, "%-6s %10.3f %10.3f\n", name.c_str(), mean * 1e3,
                 summary.min_m.at(name) * 1e3);
  }
  std::fprintf(out, "wrote %s (%.3f s)\n", summary.output.c_str(), summary.seconds);
}

nlohmann::json InteractionFieldsJson(const InteractionFieldsSummary& summary) {
  nlohmann::json json;
  json["frames"] = summary.frames;
  json["vertices"] = nlohmann::json::object();
  for (const auto& [letter, n] : summary.vertices) json["vertices"][std::string(1, letter)] = n;
  json["fields"] = nlohmann::json::object();
  for (const auto& [name, mean] : summary.mean_m) {
    json["fields"][name] = {{"mean_m", JsonNumberOrNull(mean)},
                            {"min_m", JsonNumberOrNull(summary.min_m.at(name))}};
  }
  json["output"] = summary.output.string();
  json["timing_s"] = {{"interaction_fields", summary.seconds}};
  return json;
}

}  // namespace hoikit
