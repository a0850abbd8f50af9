// Motion-forecasting errors of seed 003 §F, Eq. 12, over the M predicted frames of one
// horizon:
//   J_e = 1 / (21 M) sum_k sum_i |J^_{k,i} - J-_{k,i}|_2   (hand joints, metres)
//   T_e = 1 / M sum_k |t^_k - t-_k|_2                      (object translation, metres)
//   R_e = 1 / M sum_k arccos((Tr(R^_k^T R-_k) - 1) / 2)    (object rotation, radians)
// ^ = predicted, - = ground truth. The arccos argument is clamped to [-1, 1] (rounding
// of near-identical rotations); matrices are used as given.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hoikit {

// Each frame's joints as columns (21 for the seed's skeleton; any count, the same in
// every frame). Throws hoikit::Error (bad input) when the frame counts or joint counts
// differ, or there are no frames or joints.
double MeanJointError(const std::vector<Eigen::Matrix3Xd>& predicted,
                      const std::vector<Eigen::Matrix3Xd>& truth);
double MeanTranslationError(const std::vector<Eigen::Vector3d>& predicted,
                            const std::vector<Eigen::Vector3d>& truth);
double MeanRotationError(const std::vector<Eigen::Matrix3d>& predicted,
                         const std::vector<Eigen::Matrix3d>& truth);

}  // namespace hoikit
