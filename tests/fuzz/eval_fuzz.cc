// The evaluation files: FreiHAND / HO-3D pred.json and point lists, hoikit's hand and
// fields JSON, BOP scene_gt.json and models_info.json.
#include "fuzz_harness.h"
#include "hoikit/io/benchmarks/bop_files.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"
#include "hoikit/io/benchmarks/fields_file.h"
#include "hoikit/io/tracking/track_summary_json.h"

namespace hoikit::fuzz {

int FuzzEval(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path =
      ScratchFile({reinterpret_cast<const char*>(data) + 1, size - 1}, ".json");
  return Refusable([&] {
    switch (data[0] % 7) {
      case 0: ReadPredJson(path); break;
      case 1: ReadPointListsJson(path); break;
      case 2: ReadHoikitHandJson(path); break;
      case 3: ReadFieldsJson(path); break;
      case 4: ReadBopSceneGt(path, 1, true); break;
      case 5: ReadBopModelsInfo(path, true); break;
      default: ReadTrackSummaryReprojection(path); break;
    }
  });
}

}  // namespace hoikit::fuzz
