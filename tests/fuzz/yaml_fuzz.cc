// The YAML readers: intrinsics, rig, session, poses, mass properties, the modular
// object's truth (object configuration), the board-rig description.
#include "fuzz_harness.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/physics/mass_properties_truth_yaml.h"
#include "hoikit/io/physics/mass_properties_yaml.h"
#include "hoikit/io/session/board_rig_folder.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/pose_yaml.h"

namespace hoikit::fuzz {

int FuzzYaml(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path =
      ScratchFile({reinterpret_cast<const char*>(data) + 1, size - 1}, ".yaml");
  return Refusable([&] {
    switch (data[0] % 7) {
      case 0: ReadIntrinsicsYaml(path); break;
      case 1: ReadRigYaml(path); break;
      case 2: ReadSessionSpec(path); break;
      case 3: ReadPosesYaml(path); break;
      case 4: ReadMassPropertiesYaml(path); break;
      case 5: ReadModularObjectTruthYaml(path); break;
      default: ReadBoardRigDescription(path); break;
    }
  });
}

}  // namespace hoikit::fuzz
