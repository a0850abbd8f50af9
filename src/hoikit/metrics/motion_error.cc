#include "hoikit/metrics/motion_error.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hoikit/core/error.h"

namespace hoikit {
namespace {

template <typename T>
void CheckFrames(const std::vector<T>& predicted, const std::vector<T>& truth) {
  if (predicted.size() != truth.size()) {
    ThrowBadInput(std::to_string(predicted.size()) + " predicted frames against " +
                  std::to_string(truth.size()) + " true ones");
  }
  if (truth.empty()) ThrowBadInput("no frames to evaluate");
}

}  // namespace

double MeanJointError(const std::vector<Eigen::Matrix3Xd>& predicted,
                      const std::vector<Eigen::Matrix3Xd>& truth) {
  CheckFrames(predicted, truth);
  const Eigen::Index joints = truth.front().cols();
  if (joints == 0) ThrowBadInput("no joints to evaluate");
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (predicted[k].cols() != joints || truth[k].cols() != joints) {
      ThrowBadInput("frame " + std::to_string(k) + " has " +
                    std::to_string(predicted[k].cols()) + " predicted and " +
                    std::to_string(truth[k].cols()) + " true joints, expected " +
                    std::to_string(joints));
    }
    sum += (predicted[k] - truth[k]).colwise().norm().sum();
  }
  return sum / (static_cast<double>(joints) * static_cast<double>(truth.size()));
}

double MeanTranslationError(const std::vector<Eigen::Vector3d>& predicted,
                            const std::vector<Eigen::Vector3d>& truth) {
  CheckFrames(predicted, truth);
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) sum += (predicted[k] - truth[k]).norm();
  return sum / static_cast<double>(truth.size());
}

double MeanRotationError(const std::vector<Eigen::Matrix3d>& predicted,
                         const std::vector<Eigen::Matrix3d>& truth) {
  CheckFrames(predicted, truth);
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double c = ((predicted[k].transpose() * truth[k]).trace() - 1.0) / 2.0;
    sum += std::acos(std::clamp(c, -1.0, 1.0));
  }
  return sum / static_cast<double>(truth.size());
}

}  // namespace hoikit
