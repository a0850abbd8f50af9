// Validation of 4x4 rigid transforms read from files. Internal to io/.
#pragma once

#include <Eigen/Core>
#include <string>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {

// Reads the 4x4 !!opencv-matrix at `key` and checks it is rigid: last row 0 0 0 1,
// rotation block orthonormal with determinant +1 to 1e-6. Errors name file and key.
Rigid3d ReadRigidMatrix(const YamlNode& node, const std::string& key);

// Writes `pose` as a 4x4 !!opencv-matrix; non-finite is Error(kInternal) naming `key`.
void WriteRigidMatrix(YamlWriter& w, const std::string& key, const Rigid3d& pose);

}  // namespace hoikit
