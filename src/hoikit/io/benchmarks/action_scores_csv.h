// Action-recognition predictions and labels (seed 003 §F, Top-1/Top-5), as CSV
// (io/base/csv.h):
//
//   scores file, e.g. scores.csv            labels file, e.g. labels.csv
//   sample,cut,stir,pour,...                sample,label
//   clip_001,0.1,2.3,-0.7,...               clip_001,stir
//
// The scores file's first column is the sample name; every other column is one class
// (its header the class name) holding the sample's score for it (any finite numbers:
// logits or probabilities; only their order matters). The labels file names each
// sample's true class by its name in the scores header. Samples are matched by name;
// each appears once per file, and every labelled sample must have scores.
// See docs/formats.md.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct ActionScores {
  std::vector<std::string> classes;      // the scores header after "sample"
  std::vector<std::string> samples;      // labels file order
  std::vector<Eigen::VectorXd> scores;   // per sample, one per class
  std::vector<int> labels;               // per sample, index into classes
};

// Errors (bad input) name the file, line and column: a missing column, a repeated
// sample, a score that is not a finite number, a label that is not a class, a labelled
// sample without scores, no classes or no samples.
ActionScores ReadActionScores(const std::filesystem::path& scores_csv,
                              const std::filesystem::path& labels_csv);

}  // namespace hoikit
