#include "hoikit/report/eval_actions_report.h"

#include <string>

namespace hoikit {

void PrintEvalActions(const EvalActionsSummary& summary, FILE* out) {
  std::fprintf(out, "Action recognition: %d samples, %d classes\n", summary.samples,
               summary.classes);
  for (const TopK& top : summary.top) {
    std::fprintf(out, "Top-%d accuracy %.4f (%d of %d)\n", top.k, top.accuracy, top.correct,
                 summary.samples);
  }
}

nlohmann::json EvalActionsJson(const EvalActionsSummary& summary) {
  nlohmann::json json;
  json["samples"] = summary.samples;
  json["classes"] = summary.classes;
  json["top"] = nlohmann::json::object();
  for (const TopK& top : summary.top) {
    json["top"][std::to_string(top.k)] = {{"accuracy", top.accuracy},
                                          {"correct", top.correct}};
  }
  return json;
}

}  // namespace hoikit
