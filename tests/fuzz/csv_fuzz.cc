// The CSV readers: marker maps, marker and board corners, board visibility,
// timestamps, events, matches, forces, contact forces, contacts, BOP results, DexYCB.
#include "fuzz_harness.h"
#include "hoikit/io/benchmarks/bop_files.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"
#include "hoikit/io/calibration/board_visibility_csv.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/hands/sync_files.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/tracking/contacts_csv.h"

namespace hoikit::fuzz {

int FuzzCsv(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path =
      ScratchFile({reinterpret_cast<const char*>(data) + 1, size - 1}, ".csv");
  return Refusable([&] {
    switch (data[0] % 12) {
      case 0: ReadMarkerMapCsv(path); break;
      case 1: ReadMarkerCornersCsv(path); break;
      case 2: ReadBoardCornersCsv(path); break;
      case 3: ReadBoardVisibilityCsv(path); break;
      case 4: ReadTimestampsCsv(path, "cam00"); break;
      case 5: ReadEventsCsv(path); break;
      case 6: ReadMatchesCsv(path); break;
      case 7: ReadForcesCsv(path); break;
      case 8: ReadContactForcesCsv(path); break;
      case 9: ReadContactsCsv(path); break;
      case 10: ReadBopResultsCsv(path, true); break;
      default: ReadDexYcbText(path); break;
    }
  });
}

}  // namespace hoikit::fuzz
