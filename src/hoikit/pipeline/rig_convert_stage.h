// `hoikit rig convert IN OUT --to FORMAT [--from FORMAT]`: a rig from one tool's
// format to another's (io/calibration/rig_formats.h), the formats guessed from the
// names when not given. A model the target cannot hold is Error(kUsage) with the
// reason, before anything is written.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/calibration/rig_formats.h"

namespace hoikit {

struct RigConvertOptions {
  std::optional<RigFormat> from;  // nullopt: GuessRigFormat(in)
  std::optional<RigFormat> to;    // nullopt: GuessRigFormat(out)
};

struct RigConvertSummary {
  std::filesystem::path in, out;
  RigFormat from = RigFormat::kHoikit, to = RigFormat::kHoikit;
  std::vector<std::string> cameras;
};

RigConvertSummary ConvertRig(const std::filesystem::path& in,
                             const std::filesystem::path& out,
                             const RigConvertOptions& options);

}  // namespace hoikit
