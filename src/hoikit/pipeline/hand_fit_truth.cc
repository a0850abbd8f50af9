#include "hoikit/pipeline/hand_fit_truth.h"

#include "hoikit/core/error.h"
#include "hoikit/hand/standin_hand.h"
#include "hoikit/handfit/hand_fit.h"
#include "hoikit/io/hands/hand_mesh_file.h"
#include "hoikit/io/hands/mesh_truth_jsonl.h"
#include "hoikit/io/hands/multiview_truth.h"

namespace hoikit {

namespace fs = std::filesystem;

HandModels LoadHandModels(const std::array<fs::path, 2>& files) {
  HandModels models;
  for (int s = 0; s < 2; ++s) {
    const HandSide side = s == 0 ? HandSide::kLeft : HandSide::kRight;
    if (files[s].empty()) {
      models[s] = std::make_shared<const HandMeshModel>(StandInHandArrays(side));
      continue;
    }
    HandMeshArrays arrays = ReadHandMeshFile(files[s]);
    if (arrays.side != side) {
      ThrowBadInput(std::string("not a ") + (s == 0 ? "left" : "right") + "-hand model",
                    {files[s].string()});
    }
    try {
      models[s] = std::make_shared<const HandMeshModel>(std::move(arrays));
    } catch (const Error& e) {
      ThrowBadInput(e.what(), {files[s].string()});
    }
  }
  return models;
}

HandFitTruthPairs PairHandFitsWithTruth(const std::vector<FittedRow>& rows,
                                        const fs::path& session, const HandModels& models,
                                        const std::string& rows_file) {
  const MultiviewTruth truth = ReadMultiviewTruth(session);
  const bool with_meshes = HasMeshTruth(session);
  const MeshTruthFrames meshes =
      with_meshes ? ReadMeshTruthJsonl(session) : MeshTruthFrames{};
  HandFitTruthPairs pairs;
  pairs.has_mesh = with_meshes;
  const auto num_true = static_cast<std::int64_t>(truth.points.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const FittedRow& row = rows[r];
    const ErrorLocation where(rows_file, static_cast<int>(r) + 1, "camera");
    if (row.camera.empty()) {
      ThrowBadInput("the row does not name its camera", where,
                    "re-run hoikit hands fit: its output names the sync reference");
    }
    const auto camera = truth.cameras.find(row.camera);
    if (camera == truth.cameras.end()) {
      ThrowBadInput("camera " + row.camera + " is not in " +
                        (session / "ground_truth" / "cameras.csv").string(),
                    where);
    }
    const std::int64_t k = row.frame + camera->second.first_true_frame;
    if (row.frame < 0 || k < 0 || k >= num_true) continue;
    for (const FittedHandRecord& h : row.hands) {
      const int s = h.side == HandSide::kLeft ? 0 : 1;
      HandFrame g, p;
      g.keypoints.resize(3, kNumHandKeypoints);
      p.keypoints.resize(3, kNumHandKeypoints);
      for (int i = 0; i < kNumHandKeypoints; ++i) {
        g.keypoints.col(i) = truth.points[k][s][i];
        p.keypoints.col(i) = h.fit.keypoints[i];
      }
      const std::optional<MeshHandTruth>* mesh =
          with_meshes && k < static_cast<std::int64_t>(meshes.size()) ? &meshes[k][s]
                                                                      : nullptr;
      if (mesh && *mesh && (*mesh)->vertices.cols() == models[s]->num_vertices()) {
        g.vertices = (*mesh)->vertices;
        p.vertices = PoseFittedHand(*models[s], h.space, h.shape, h.fit).vertices;
      } else {
        pairs.has_mesh = false;
      }
      pairs.gt.push_back(std::move(g));
      pairs.pred.push_back(std::move(p));
      pairs.rows.push_back(r);
      pairs.sides.push_back(s);
      pairs.true_frames.push_back(k);
    }
  }
  if (!pairs.has_mesh) {
    for (HandFrame& f : pairs.gt) f.vertices.resize(3, 0);
    for (HandFrame& f : pairs.pred) f.vertices.resize(3, 0);
  }
  return pairs;
}

}  // namespace hoikit
