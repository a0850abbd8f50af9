#include "hoikit/io/benchmarks/action_scores_csv.h"

#include <map>

#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

ActionScores ReadActionScores(const std::filesystem::path& scores_csv,
                              const std::filesystem::path& labels_csv) {
  const CsvTable scores = CsvTable::Read(scores_csv);
  scores.RequireColumns({"sample"});
  ActionScores out;
  for (const std::string& name : scores.header()) {
    if (name != "sample") out.classes.push_back(name);
  }
  if (out.classes.empty()) {
    ThrowBadInput("no class columns after \"sample\"",
                  {scores.source(), scores.header_line()});
  }
  std::map<std::string, std::size_t> by_sample;  // name -> row
  for (std::size_t row = 0; row < scores.num_rows(); ++row) {
    const std::string& sample = scores.String(row, "sample");
    const auto [it, fresh] = by_sample.emplace(sample, row);
    if (!fresh) {
      ThrowBadInput("sample \"" + sample + "\" appears twice (first on line " +
                        std::to_string(scores.Line(it->second)) + ")",
                    scores.Where(row, "sample"));
    }
  }
  std::map<std::string, int> class_index;
  for (std::size_t c = 0; c < out.classes.size(); ++c) class_index[out.classes[c]] = c;
  const CsvTable labels = CsvTable::Read(labels_csv);
  labels.RequireColumns({"sample", "label"});
  std::map<std::string, int> labelled;
  for (std::size_t row = 0; row < labels.num_rows(); ++row) {
    const std::string& sample = labels.String(row, "sample");
    const auto [first, fresh] = labelled.emplace(sample, labels.Line(row));
    if (!fresh) {
      ThrowBadInput("sample \"" + sample + "\" appears twice (first on line " +
                        std::to_string(first->second) + ")",
                    labels.Where(row, "sample"));
    }
    const auto label = class_index.find(labels.String(row, "label"));
    if (label == class_index.end()) {
      ThrowBadInput("label \"" + labels.String(row, "label") + "\" is not a class of " +
                        scores.source(),
                    labels.Where(row, "label"));
    }
    const auto scored = by_sample.find(sample);
    if (scored == by_sample.end()) {
      ThrowBadInput("sample \"" + sample + "\" has no scores in " + scores.source(),
                    labels.Where(row, "sample"));
    }
    Eigen::VectorXd values(out.classes.size());
    for (std::size_t c = 0; c < out.classes.size(); ++c) {
      values[c] = scores.Double(scored->second, out.classes[c]);
    }
    out.samples.push_back(sample);
    out.scores.push_back(std::move(values));
    out.labels.push_back(label->second);
  }
  if (out.samples.empty()) ThrowBadInput("no labelled samples", {labels.source()});
  return out;
}

}  // namespace hoikit
