// The object-registration world (seed 003 C.1): an object mesh, markers stuck at random
// points of its surface (area-weighted), their centres `marker_radius` out along the
// face normal, seen in a tracked rigid body's frame with Gaussian noise. The truth is
// object_from_body. Three shapes (metres, object frame centred on the origin):
//   blob  an irregular 10 x 6 x 4 cm star-shaped blob without symmetries (1,536 faces)
//   tool  an irregular 20 x 5 x 3.6 cm elongated blob, like a tool's handle and head
//   box   a rounded 8 x 5 x 3 cm box: symmetric under the three half-turns about its
//         axes, so four poses fit the markers equally (the ambiguity to report)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"
#include "hoikit/geometry/triangle_mesh.h"

namespace hoikit {

struct SurfaceMarkersWorldOptions {
  std::string shape = "blob";  // blob | tool | box
  int markers = 14;            // seed 003 C.1: 4 tracked + 10 more
  double noise = 0.0005;       // metres, Gaussian per axis on each marker in the body frame
  double marker_radius = 0.004;  // metres (seed 003 C.1: 4 mm markers)
  std::uint64_t seed = 1;
  void Check() const;  // throws hoikit::Error (usage) naming the option
};

struct SurfaceMarkersWorld {
  TriangleMesh mesh;                // object frame, metres
  Rigid3d object_from_body;         // the truth
  Eigen::Matrix3Xd in_object;       // noiseless marker centres (metres)
  Eigen::Matrix3Xd in_body;         // with noise (metres)
};

const std::vector<std::string>& ObjectShapeNames();
// Throws hoikit::Error (usage) for a name not in ObjectShapeNames().
TriangleMesh ObjectShapeMesh(const std::string& shape);

SurfaceMarkersWorld MakeSurfaceMarkersWorld(const SurfaceMarkersWorldOptions& options);

}  // namespace hoikit
