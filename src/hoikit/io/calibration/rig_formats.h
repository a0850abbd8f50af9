// Every rig format hoikit converts to and from, by name (docs/formats.md, "Other
// tools' rig formats"): one file per format beside this one.
//
// | name    | file                          | cameras | models                     |
// |---------|-------------------------------|---------|----------------------------|
// | hoikit  | rig YAML (rig_yaml.h)         | any     | all                        |
// | opencv  | stereo YAML (opencv_stereo_yaml.h) | 2  | all, one per rig           |
// | kalibr  | camchain.yaml (kalibr_camchain.h)  | any | opencv with k3 = 0, fisheye |
// | anipose | calibration.toml (anipose_toml.h)  | any | opencv, fisheye            |
// | mccalib | calibrated_cameras_data.yml (mccalib_yaml.h) | any | opencv, fisheye |
// | colmap  | folder with cameras.txt + images.txt (colmap_rig.h) | any | all     |
//
// A model a format cannot hold is refused with the reason (Error(kUsage)), never
// approximated.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "hoikit/camera/rig.h"

namespace hoikit {

enum class RigFormat { kHoikit, kOpenCv, kKalibr, kAnipose, kMcCalib, kColmap };

std::string_view ToString(RigFormat format);
// ToString()'s names; false on anything else.
bool ParseRigFormat(std::string_view name, RigFormat* format);
// The format a path's name says: a folder or cameras.txt/images.txt -> colmap,
// .toml -> anipose, a name containing "camchain" -> kalibr, calibrated_cameras_data.yml
// -> mccalib, a name containing "stereo" -> opencv; other .yaml/.yml names -> hoikit. Error(kUsage) when the name says
// nothing ("use --from / --to").
RigFormat GuessRigFormat(const std::filesystem::path& path);

// The rig in `path` (the rig frame of a chained format is its first camera).
Rig ReadRigAs(const std::filesystem::path& path, RigFormat format);
// Writes `rig` as `format` (colmap: `path` is the folder).
void WriteRigAs(const std::filesystem::path& path, const Rig& rig, RigFormat format);

}  // namespace hoikit
