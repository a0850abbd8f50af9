#include "hoikit/io/calibration/rig_formats.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/anipose_toml.h"
#include "hoikit/io/calibration/colmap_rig.h"
#include "hoikit/io/calibration/kalibr_camchain.h"
#include "hoikit/io/calibration/mccalib_yaml.h"
#include "hoikit/io/calibration/opencv_stereo_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

constexpr std::array<std::pair<RigFormat, std::string_view>, 6> kNames = {{
    {RigFormat::kHoikit, "hoikit"},
    {RigFormat::kOpenCv, "opencv"},
    {RigFormat::kKalibr, "kalibr"},
    {RigFormat::kAnipose, "anipose"},
    {RigFormat::kMcCalib, "mccalib"},
    {RigFormat::kColmap, "colmap"},
}};

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return text;
}

}  // namespace

std::string_view ToString(RigFormat format) {
  for (const auto& [f, name] : kNames) {
    if (f == format) return name;
  }
  return "hoikit";
}

bool ParseRigFormat(std::string_view name, RigFormat* format) {
  for (const auto& [f, n] : kNames) {
    if (n == name) {
      *format = f;
      return true;
    }
  }
  return false;
}

RigFormat GuessRigFormat(const fs::path& path) {
  const std::string name = Lower(path.filename().string());
  const std::string ext = Lower(path.extension().string());
  std::error_code ec;
  if (fs::is_directory(path, ec) || name == "cameras.txt" || name == "images.txt" ||
      (ext.empty() && !name.empty())) {
    return RigFormat::kColmap;
  }
  if (ext == ".toml") return RigFormat::kAnipose;
  if (name.find("camchain") != std::string::npos) return RigFormat::kKalibr;
  if (name.find("calibrated_cameras_data") != std::string::npos) return RigFormat::kMcCalib;
  if (name.find("stereo") != std::string::npos) return RigFormat::kOpenCv;
  if (ext == ".yaml" || ext == ".yml") return RigFormat::kHoikit;
  ThrowUsage("cannot tell the rig format of '" + path.string() + "' from its name",
             "say it with --from / --to: hoikit, opencv, kalibr, anipose, mccalib, colmap");
}

Rig ReadRigAs(const fs::path& path, RigFormat format) {
  const fs::path colmap_dir =
      fs::is_directory(path) ? path : path.parent_path();
  switch (format) {
    case RigFormat::kHoikit: return ReadRigYaml(path).rig;
    case RigFormat::kOpenCv: return ReadOpenCvStereoYaml(path);
    case RigFormat::kKalibr: return ReadKalibrCamchain(path);
    case RigFormat::kAnipose: return ReadAniposeToml(path);
    case RigFormat::kMcCalib: return ReadMcCalibYaml(path);
    case RigFormat::kColmap: return ReadColmapRig(colmap_dir);
  }
  return {};
}

void WriteRigAs(const fs::path& path, const Rig& rig, RigFormat format) {
  switch (format) {
    case RigFormat::kHoikit: {
      RigFile file;
      file.rig = rig;
      file.frame = "ref";
      WriteRigYaml(path, file);
      return;
    }
    case RigFormat::kOpenCv: WriteOpenCvStereoYaml(path, rig); return;
    case RigFormat::kKalibr: WriteKalibrCamchain(path, rig); return;
    case RigFormat::kAnipose: WriteAniposeToml(path, rig); return;
    case RigFormat::kMcCalib: WriteMcCalibYaml(path, rig); return;
    case RigFormat::kColmap: WriteColmapRig(path, rig); return;
  }
}

}  // namespace hoikit
