#include "hoikit/hand/skeleton.h"

#include <cassert>

namespace hoikit {

std::string_view HandKeypointName(int index) {
  static constexpr std::array<std::string_view, kNumHandKeypoints> kNames = {
      "wrist",      "thumb_cmc", "thumb_mcp", "thumb_ip",   "thumb_tip",  "index_mcp",
      "index_pip",  "index_dip", "index_tip", "middle_mcp", "middle_pip", "middle_dip",
      "middle_tip", "ring_mcp",  "ring_pip",  "ring_dip",   "ring_tip",   "pinky_mcp",
      "pinky_pip",  "pinky_dip", "pinky_tip"};
  assert(index >= 0 && index < kNumHandKeypoints);
  return kNames[index];
}

std::string_view HandSideName(HandSide side) {
  return side == HandSide::kLeft ? "left" : "right";
}

std::optional<HandSide> ParseHandSide(std::string_view name) {
  if (name == "left") return HandSide::kLeft;
  if (name == "right") return HandSide::kRight;
  return std::nullopt;
}

}  // namespace hoikit
