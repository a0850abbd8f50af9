// `hoikit handover --hand-network SPEC.json` on live input: the user's hand network
// (detect/hand_network.h, its spec io/handover/hand_network_spec_json.h) on the hand the
// proximity gate holds at an object, every gated frame, mapped into hoikit's hand model
// (the stand-in unless .hkm files are given: MANO's own when the user imported them).
// The crop is the hand's box (its keypoints' bounding box) made square and grown by the
// spec's box_scale; with a camera_offset the hand is placed in the camera frame of the
// live camera model (given or guessed), else it is wrist-relative.
#pragma once

#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>

#include "hoikit/camera/camera.h"
#include "hoikit/detect/hand_network.h"
#include "hoikit/io/handover/results_jsonl.h"
#include "hoikit/pipeline/handover_inputs.h"

namespace hoikit {

struct GatedHandNetworkResult {
  int hand = -1;  // index into the frame's hands
  HandNetworkResult result;
};

class HandoverHandNetwork {
 public:
  // Reads the spec and the models (left, right; empty: the stand-in) and loads the
  // network. Throws Error(kBadInput) naming the spec file and key, the model file, or a
  // model file of the wrong side.
  HandoverHandNetwork(const std::filesystem::path& spec,
                      const std::array<std::filesystem::path, 2>& models);

  // The network on the gated hand of `result`; nullopt when the frame is not gated on a
  // hand. Throws Error(kBadInput) (spec file, key) for outputs it cannot map.
  std::optional<GatedHandNetworkResult> Run(const cv::Mat& rgb,
                                            const HandoverInput& input,
                                            const HandoverFrameResult& result,
                                            const Camera& camera);

  const HandNetworkSpec& spec() const { return network_.spec(); }

 private:
  HandNetwork network_;
};

}  // namespace hoikit
