#include "hoikit/pipeline/handover_hand_network.h"

#include "hoikit/io/handover/hand_network_spec_json.h"
#include "hoikit/pipeline/hand_fit_truth.h"

namespace hoikit {

HandoverHandNetwork::HandoverHandNetwork(
    const std::filesystem::path& spec, const std::array<std::filesystem::path, 2>& models)
    : network_(ReadHandNetworkSpec(spec), LoadHandModels(models)) {}

std::optional<GatedHandNetworkResult> HandoverHandNetwork::Run(
    const cv::Mat& rgb, const HandoverInput& input, const HandoverFrameResult& result,
    const Camera& camera) {
  const int hand = result.gate.hand;
  if (result.gate.decision != GateDecision::kHandObject || hand < 0 ||
      hand >= static_cast<int>(input.hands.size())) {
    return std::nullopt;
  }
  const HandObservation& h = input.hands[static_cast<std::size_t>(hand)];
  const CropRegion crop = HandCropOfBox({h.box.x0, h.box.y0}, {h.box.x1, h.box.y1},
                                        network_.spec().box_scale);
  if (!(crop.width > 0.0)) return std::nullopt;  // a hand without a box
  return GatedHandNetworkResult{hand, network_.Run(rgb, crop, h.side, &camera)};
}

}  // namespace hoikit
