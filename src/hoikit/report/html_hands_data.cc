#include "hoikit/report/html_hands_data.h"

#include <algorithm>
#include <charconv>

#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/metrics/point_errors.h"
#include "hoikit/pipeline/hand_fit_truth.h"
#include "hoikit/report/html_part_loader.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

// hands/meshes/<side>_<frame>.ply, the first kReportMaxMeshFrames frames.
void LoadMeshes(const fs::path& dir, ReportProblems& problems, HandsReportData& d) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    d.meshes_absent = dir.string() + " not found (run `hoikit hands fit --meshes`)";
    return;
  }
  std::map<std::int64_t, std::vector<std::pair<HandSide, fs::path>>> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t bar = name.find('_');
    if (e.path().extension() != ".ply" || bar == std::string::npos) continue;
    const std::optional<HandSide> side = ParseHandSide(name.substr(0, bar));
    std::int64_t frame = 0;
    const std::string digits = e.path().stem().string().substr(bar + 1);
    const auto [end, err] =
        std::from_chars(digits.data(), digits.data() + digits.size(), frame);
    if (!side || err != std::errc() || end != digits.data() + digits.size()) continue;
    files[frame].emplace_back(*side, e.path());
  }
  for (const auto& [frame, sides] : files) {
    if (static_cast<int>(d.meshes.size()) >= kReportMaxMeshFrames) break;
    for (const auto& [side, path] : sides) {
      problems.Catch(path, [&] {
        TriangleMesh mesh = ReadPly(path.string());
        d.meshes[frame].push_back(
            {side, std::move(mesh.vertices), std::move(mesh.faces)});
      });
    }
  }
  if (d.meshes.empty()) d.meshes_absent = dir.string() + " holds no readable mesh";
}

}  // namespace

std::optional<std::array<std::array<Eigen::Vector3d, kNumHandKeypoints>, 2>> TrueHandsAt(
    const MultiviewTruth& truth, std::int64_t reference_frame) {
  if (truth.camera_names.empty()) return std::nullopt;
  const std::int64_t k =
      reference_frame + truth.cameras.at(truth.camera_names.front()).first_true_frame;
  if (k < 0 || k >= static_cast<std::int64_t>(truth.points.size())) return std::nullopt;
  return truth.points[static_cast<std::size_t>(k)];
}

HandKeypointErrors ComputeHandKeypointErrors(const std::vector<Hands3dRow>& rows,
                                             const MultiviewTruth& truth) {
  std::vector<PointErrorAccumulator> per_keypoint(kNumHandKeypoints,
                                                  PointErrorAccumulator(1, PckOptions{}));
  HandKeypointErrors out;
  double sum_mm = 0.0;
  for (const Hands3dRow& row : rows) {
    const auto true_hands = TrueHandsAt(truth, row.frame);
    if (!true_hands) continue;
    for (const Hand3dRecord& hand : row.hands) {
      const auto& true_points = (*true_hands)[hand.side == HandSide::kLeft ? 0 : 1];
      for (int k = 0; k < kNumHandKeypoints; ++k) {
        if (!hand.points[k]) continue;
        const double error_m = (*hand.points[k] - true_points[k]).norm();
        per_keypoint[k].Add(Eigen::VectorXd::Constant(1, error_m));
        sum_mm += 1000.0 * error_m;
        ++out.total_points;
      }
    }
  }
  for (int k = 0; k < kNumHandKeypoints; ++k) {
    out.points[k] = per_keypoint[k].num_frames();
    if (out.points[k] > 0) out.mpjpe_mm[k] = 1000.0 * per_keypoint[k].Summarise().mean;
  }
  if (out.total_points > 0) out.mpjpe_mm_all = sum_mm / out.total_points;
  return out;
}

double HandCameraValidity::KeptViewFraction() const {
  return hand_views > 0 ? static_cast<double>(kept_views) / hand_views : 0.0;
}
double HandCameraValidity::KeptKeypointFraction() const {
  return hand_views > 0 ? static_cast<double>(kept_keypoints) /
                              (static_cast<double>(kNumHandKeypoints) * hand_views)
                        : 0.0;
}
double HandCameraValidity::GrossFraction() const {
  return true_seen > 0 ? static_cast<double>(true_gross) / true_seen : 0.0;
}

std::vector<HandCameraValidity> ComputeHandCameraValidity(
    const std::vector<Hands3dRow>& rows, const std::vector<std::string>& cameras,
    const MultiviewTruth* truth) {
  std::vector<HandCameraValidity> out;
  const auto entry = [&](const std::string& name) -> HandCameraValidity& {
    for (HandCameraValidity& v : out)
      if (v.camera == name) return v;
    out.push_back({name});
    return out.back();
  };
  for (const std::string& c : cameras) entry(c);
  for (const Hands3dRow& row : rows) {
    for (const Hand3dRecord& hand : row.hands) {
      for (const auto& [camera, flags] : hand.valid) {
        HandCameraValidity& v = entry(camera);
        const long kept = std::count(flags.begin(), flags.end(), true);
        ++v.hand_views;
        v.kept_views += kept > 0 ? 1 : 0;
        v.kept_keypoints += kept;
      }
    }
  }
  if (truth == nullptr) return out;
  for (HandCameraValidity& v : out) {
    const auto it = truth->cameras.find(v.camera);
    if (it == truth->cameras.end()) continue;
    for (const auto& [frame, sides] : it->second.labels) {
      for (const std::string& labels : sides) {
        for (const char label : labels) {
          if (label == '-') continue;
          ++v.true_seen;
          v.true_gross += IsGross(label) ? 1 : 0;
        }
      }
    }
  }
  return out;
}

HandsReportData LoadHandsReportData(const fs::path& session, ReportProblems& problems) {
  HandsReportData d;
  d.rig = LoadReportPart<RigFile>(session / "rig.yaml",
                                  "a multi-view hands session has it at the top",
                                  problems, ReadRigYaml);
  const fs::path keypoints = session / "hands" / "keypoints3d.jsonl";
  d.keypoints3d = LoadReportPart<std::vector<Hands3dRow>>(
      keypoints, "run `hoikit hands triangulate`", problems, ReadHands3dJsonl);
  d.truth = LoadReportPart<MultiviewTruth>(
      session / "ground_truth" / "cameras.csv", "synthetic hands sessions only", problems,
      [&](const fs::path&) { return ReadMultiviewTruth(session); });
  const fs::path fit = session / "hands" / "hand_fit.jsonl";
  d.fit = LoadReportPart<std::vector<FittedRow>>(fit, "run `hoikit hands fit`", problems,
                                                 ReadHandFitJsonl);
  if (!d.fit || !d.truth) {
    d.fit_evaluation.absent = d.fit ? d.truth.absent : d.fit.absent;
  } else {
    std::string why;
    const std::string failure = problems.Catch(fit, [&] {
      const HandFitTruthPairs pairs =
          PairHandFitsWithTruth(*d.fit, session, LoadHandModels({}), fit.string());
      if (pairs.gt.empty()) {
        why = "no fitted hand is in the true frames";
        return;
      }
      d.fit_evaluation.value = EvaluateHands(pairs.gt, pairs.pred);
    });
    d.fit_evaluation.absent = failure.empty() ? why : failure;
  }
  if (d.fit)
    LoadMeshes(session / "hands" / "meshes", problems, d);
  else
    d.meshes_absent = d.fit.absent;
  return d;
}

}  // namespace hoikit
