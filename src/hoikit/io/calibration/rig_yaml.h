// A camera rig as one OpenCV FileStorage YAML: every camera's intrinsics (the keys of
// intrinsics_yaml.h) and its pose in the rig frame, nested under the camera's name:
//
//   %YAML:1.0
//   ---
//   rig_frame: box                 # the frame the poses map from
//   camera_names: [ left, right, top, front ]
//   cameras:
//     left:
//       image_width: 1920
//       ...                        # intrinsics keys
//       cam_from_box: !!opencv-matrix   # 4x4 [R t; 0 1], metres; key is
//       cam_from_<rig_frame> locate_statistics: {...}   # optional, seed 004 Table 6.2
//
// See docs/formats.md.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "hoikit/camera/rig.h"
#include "hoikit/io/calibration/reprojection_stats.h"

namespace hoikit {

struct RigFile {
  Rig rig;                    // RigCamera::cam_from_rig is cam_from_<frame>
  std::string frame = "box";  // "box" for an acquisition box, "ref" for a board rig
  // Optional statistics, by camera name (cameras without an entry have none).
  std::map<std::string, CalibrationStats> calibration;  // of the intrinsics
  std::map<std::string, ReprojectionStats> locate;      // of cam_from_<frame>
};

// Writes atomically. Camera names must be unique, non-empty identifiers (letters,
// digits, '_', '-'); an invalid camera or a non-finite pose is Error(kInternal).
void WriteRigYaml(const std::filesystem::path& path, const RigFile& rig);
// Shorthand for a rig with frame "box" and no statistics.
void WriteRigYaml(const std::filesystem::path& path, const Rig& rig);

// Reads and validates (every intrinsics check of ReadIntrinsicsYaml, plus a 4x4 pose
// whose last row is 0 0 0 1 and whose rotation is orthonormal to 1e-6). Cameras keep
// the order of `camera_names`. Errors name the file and key
// ("cameras.left.cam_from_box").
RigFile ReadRigYaml(const std::filesystem::path& path);

}  // namespace hoikit
