// The object of `hoikit hands fit --object MESH --object-poses CSV`
// (pipeline/hands_fit_stage.h): its closed mesh and per-frame poses, the surfaces the
// fit's contact terms see, and the measures of the fitted hands against it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "hoikit/geometry/triangle_mesh.h"
#include "hoikit/handfit/contact.h"
#include "hoikit/io/benchmarks/mesh_poses_csv.h"

namespace hoikit {

struct FitObject {
  TriangleMesh mesh;  // object frame, metres
  MeshPoses poses;    // frame of the sync reference -> 'o' -> rig_from_object
};

// Reads both files. A mesh that is not closed (no inside for Eq. 11), a poses file
// without mesh "o": Error(kBadInput) naming the file.
FitObject ReadFitObject(const std::filesystem::path& mesh,
                        const std::filesystem::path& poses);

// The object's surface in the rig frame for each reference frame (kNoFrame or no pose:
// nullopt).
std::vector<std::optional<ObjectSurface>> ObjectSurfaces(
    const FitObject& object, const std::vector<std::int64_t>& reference_frames);

// The object's mesh placed in the rig frame at reference frame `frame` (nullopt without
// a pose).
std::optional<TriangleMesh> PlacedObjectMesh(const FitObject& object, std::int64_t frame);

}  // namespace hoikit
