// hoikit simulate object-markers as a stage: the object-registration world
// (sim/surface_markers_world.h) written as the inputs of `hoikit object register` with
// its truth:
//   <root>/object.ply      the mesh (metres, object frame; io/base/ply_writer.h)
//   <root>/markers.csv     id,x,y,z of each marker in the body frame (metres, with noise)
//   <root>/truth.yaml      object_from_body (pose YAML, io/tracking/pose_yaml.h, step 0)
#pragma once

#include <filesystem>

#include "hoikit/sim/surface_markers_world.h"

namespace hoikit {

struct ObjectMarkersSummary {
  SurfaceMarkersWorldOptions world;
  int faces = 0;
  std::filesystem::path mesh, markers, truth;
};

// Throws Error(kIo) naming the path when it cannot be written.
ObjectMarkersSummary WriteObjectMarkersWorld(const std::filesystem::path& root,
                                             const SurfaceMarkersWorldOptions& options);

}  // namespace hoikit
