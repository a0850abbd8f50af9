#include "hoikit/hand/mano_layout.h"

namespace hoikit {

std::string_view ManoJointName(int joint) {
  static constexpr std::string_view kNames[kMeshJoints] = {
      "wrist",  "index1", "index2", "index3", "middle1", "middle2", "middle3", "pinky1",
      "pinky2", "pinky3", "ring1",  "ring2",  "ring3",   "thumb1",  "thumb2",  "thumb3"};
  return joint >= 0 && joint < kMeshJoints ? kNames[joint] : std::string_view("?");
}

}  // namespace hoikit
