#include "fuzz_harness.h"

namespace hoikit::fuzz {

const std::vector<FuzzTarget>& FuzzTargets() {
  static const std::vector<FuzzTarget> targets = {
      {"csv", FuzzCsv},         {"yaml", FuzzYaml},       {"keypoints", FuzzKeypoints},
      {"eval", FuzzEval},       {"ply", FuzzPly},         {"ranging", FuzzRanging},
      {"device_line", FuzzDeviceLine}};
  return targets;
}

}  // namespace hoikit::fuzz
