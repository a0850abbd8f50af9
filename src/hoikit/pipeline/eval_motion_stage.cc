#include "hoikit/pipeline/eval_motion_stage.h"

#include <map>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/motion_csv.h"
#include "hoikit/metrics/motion_error.h"

namespace hoikit {
namespace {

// The first (horizon, frame) of `a` that `b` lacks, as an error naming `a`'s line.
void RequirePairs(const MotionFile& a, const MotionFile& b, const std::string& what) {
  for (const auto& [key, frame] : a.frames) {
    if (!b.frames.count(key)) {
      ThrowBadInput("horizon " + key.first + " frame " + std::to_string(key.second) +
                        " has no " + what + " in " + b.source,
                    {a.source, frame.line});
    }
  }
}

}  // namespace

EvalMotionSummary EvaluateMotion(const std::filesystem::path& predicted,
                                 const std::filesystem::path& truth) {
  const MotionFile pred = ReadMotionCsv(predicted);
  const MotionFile gt = ReadMotionCsv(truth);
  if (pred.joints != gt.joints) {
    ThrowBadInput(std::to_string(pred.joints) + " joints per frame in " + pred.source +
                      " but " + std::to_string(gt.joints) + " in " + gt.source,
                  {pred.source});
  }
  RequirePairs(gt, pred, "prediction");
  RequirePairs(pred, gt, "true frame");
  struct Frames {
    std::vector<Eigen::Matrix3Xd> joints[2];
    std::vector<Eigen::Vector3d> translations[2];
    std::vector<Eigen::Matrix3d> rotations[2];
  };
  std::map<std::string, Frames> by_horizon;
  for (const auto& [key, frame] : gt.frames) {
    const MotionFrame& p = pred.frames.at(key);
    Frames& f = by_horizon[key.first];
    f.joints[0].push_back(p.joints);
    f.joints[1].push_back(frame.joints);
    f.translations[0].push_back(p.translation);
    f.translations[1].push_back(frame.translation);
    f.rotations[0].push_back(p.rotation);
    f.rotations[1].push_back(frame.rotation);
  }
  EvalMotionSummary summary;
  summary.joints = gt.joints;
  for (const auto& [name, f] : by_horizon) {
    HorizonErrors h;
    h.horizon = name;
    h.frames = static_cast<int>(f.joints[0].size());
    h.joint_error = MeanJointError(f.joints[0], f.joints[1]);
    h.translation_error = MeanTranslationError(f.translations[0], f.translations[1]);
    h.rotation_error = MeanRotationError(f.rotations[0], f.rotations[1]);
    summary.joint_error += h.joint_error / by_horizon.size();
    summary.translation_error += h.translation_error / by_horizon.size();
    summary.rotation_error += h.rotation_error / by_horizon.size();
    summary.horizons.push_back(h);
  }
  return summary;
}

}  // namespace hoikit
