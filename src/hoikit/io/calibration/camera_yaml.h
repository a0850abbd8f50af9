// The intrinsics keys shared by intrinsics_yaml.cc (at the top level) and rig_yaml.cc
// (under cameras.<name>), and the statistics maps. Internal to io/.
#pragma once

#include <string>

#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/reprojection_stats.h"

namespace hoikit {

// Writes image_width, image_height, camera_model, fisheye_model, camera_matrix,
// distortion_coefficients and, with stats, avg_reprojection_error, nr_of_frames and
// calibration_statistics into the current map of `w`. An invalid camera is
// Error(kInternal) naming the file.
void WriteCameraKeys(YamlWriter& w, const Camera& camera, const CalibrationStats* stats);
// Reads and validates the keys WriteCameraKeys writes (see ReadIntrinsicsYaml).
Intrinsics ReadCameraKeys(const YamlNode& node);

// `key: { rms_px, mean_px, median_px, std_px, max_px, num_corners, num_markers }`.
void WriteReprojectionStats(YamlWriter& w, const std::string& key,
                            const ReprojectionStats& stats);
ReprojectionStats ReadReprojectionStats(const YamlNode& node);

}  // namespace hoikit
