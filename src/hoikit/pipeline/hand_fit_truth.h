// Fitted hands (io/hands/hand_fit_jsonl.h) against a synthetic session's ground truth
// (io/hands/multiview_truth.h, mesh_truth_jsonl.h), shared by `hoikit hands fit` and
// `hoikit eval hand --format hand-fit`. Each fitted hand of a row is paired with the
// true hand of the true frame its row shows: frame + the first_true_frame of the row's
// camera (ground_truth/cameras.csv). Vertices are paired when the session has mesh
// truth whose vertex count is the fitting model's; the fitted mesh is posed from the
// record's parameters with that model (hand/mesh_skinning.h).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hoikit/hand/mesh_skinning.h"
#include "hoikit/io/hands/hand_fit_jsonl.h"
#include "hoikit/metrics/hand_eval.h"

namespace hoikit {

// The hand models of the left and right hands (index 0, 1).
using HandModels = std::array<std::shared_ptr<const HandMeshModel>, 2>;

// The models in `files` (.hkm, io/hands/hand_mesh_file.h); an empty path is hoikit's
// stand-in of that side. A file of the other side or an inconsistent one is
// Error(kBadInput) naming the file.
HandModels LoadHandModels(const std::array<std::filesystem::path, 2>& files);

struct HandFitTruthPairs {
  std::vector<HandFrame> gt, pred;  // one per fitted hand whose true frame exists
  std::vector<std::size_t> rows;    // the index into the fitted rows of each pair
  std::vector<int> sides;           // 0 left, 1 right
  std::vector<std::int64_t> true_frames;
  // Every pair has vertices (else none has: keypoints only).
  bool has_mesh = false;
};

// Pairs the fitted hands of `rows` with the truth of `session`. Every row needs its
// camera (FittedRow::camera) and the camera must be in the truth: otherwise
// Error(kBadInput) naming `rows_file` and the row's line (1-based row index + 1).
// Rows outside the true frames are left out.
HandFitTruthPairs PairHandFitsWithTruth(const std::vector<FittedRow>& rows,
                                        const std::filesystem::path& session,
                                        const HandModels& models,
                                        const std::string& rows_file);

}  // namespace hoikit
