#include "hoikit/pipeline/rig_convert_stage.h"

namespace hoikit {

RigConvertSummary ConvertRig(const std::filesystem::path& in,
                             const std::filesystem::path& out,
                             const RigConvertOptions& options) {
  RigConvertSummary summary;
  summary.in = in;
  summary.out = out;
  summary.from = options.from ? *options.from : GuessRigFormat(in);
  summary.to = options.to ? *options.to : GuessRigFormat(out);
  const Rig rig = ReadRigAs(in, summary.from);
  WriteRigAs(out, rig, summary.to);
  summary.cameras = rig.Names();
  return summary;
}

}  // namespace hoikit
