// MeshLab projects (.mlp), MeshLab's own XML document (what File > Save Project
// writes and File > Open Project reads):
//
//   <!DOCTYPE MeshLabDocument>
//   <MeshLabProject>
//    <MeshGroup>
//     <MLMesh label="step_000 object" filename="meshes/object.ply" visible="1">
//      <MLMatrix44>
//   r00 r01 r02 t0
//   r10 r11 r12 t1
//   r20 r21 r22 t2
//   0 0 0 1
//   </MLMatrix44>
//     </MLMesh>
//    </MeshGroup>
//    <RasterGroup/>
//   </MeshLabProject>
//
// Each layer is a mesh file (relative to the project's folder) placed by a row-major
// 4x4 matrix, here world_from_mesh (box_from_object, box_from_finger). Seed 004 §5.2.3
// wrote one such project to show the estimated poses (Fig. 5.6).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

struct MeshLabLayer {
  std::string label;     // shown in MeshLab's layer dialog (XML-escaped on write)
  std::string filename;  // mesh path relative to the project file, '/' separators
  Rigid3d world_from_mesh;
  bool visible = true;
};

// The project's XML text. A non-finite pose is Error(kInternal).
std::string MeshLabProjectXml(const std::vector<MeshLabLayer>& layers);
// Writes it atomically; a non-finite pose is Error(kInternal).
void WriteMeshLabProject(const std::filesystem::path& path,
                         const std::vector<MeshLabLayer>& layers);

}  // namespace hoikit
