#include "hoikit/interaction/handover_state.h"

#include <array>

namespace hoikit {

namespace {
constexpr std::array<std::string_view, kNumHandoverStates> kNames = {
    "idle", "approach", "grasp", "offer", "transfer", "released"};
}  // namespace

std::string_view HandoverStateName(HandoverState state) {
  return kNames[static_cast<int>(state)];
}

bool ParseHandoverState(std::string_view name, HandoverState* state) {
  for (int i = 0; i < kNumHandoverStates; ++i) {
    if (kNames[i] == name) {
      *state = static_cast<HandoverState>(i);
      return true;
    }
  }
  return false;
}

HandoverState NextHandoverState(HandoverState state, const HandoverPredicates& p) {
  const HandoverState let_go = p.near ? HandoverState::kApproach : HandoverState::kIdle;
  switch (state) {
    case HandoverState::kIdle:
      if (p.holding) return HandoverState::kGrasp;
      return p.near ? HandoverState::kApproach : HandoverState::kIdle;
    case HandoverState::kApproach:
      if (p.holding) return HandoverState::kGrasp;
      return p.away ? HandoverState::kIdle : HandoverState::kApproach;
    case HandoverState::kGrasp:
      if (!p.holding) return let_go;
      return p.offered ? HandoverState::kOffer : HandoverState::kGrasp;
    case HandoverState::kOffer:
      if (!p.holding) return let_go;
      if (p.engaged) return HandoverState::kTransfer;
      return p.offered ? HandoverState::kOffer : HandoverState::kGrasp;
    case HandoverState::kTransfer:
      return p.holding ? HandoverState::kTransfer : HandoverState::kReleased;
    case HandoverState::kReleased:
      if (p.holding) return HandoverState::kGrasp;
      return p.away ? HandoverState::kIdle : HandoverState::kReleased;
  }
  return state;
}

bool HandoverZone::Contains(const Eigen::Vector3d& p, double margin_m) const {
  for (int i = 0; i < 3; ++i) {
    if (p[i] < min_m[i] - margin_m || p[i] > max_m[i] + margin_m) return false;
  }
  return true;
}

}  // namespace hoikit
