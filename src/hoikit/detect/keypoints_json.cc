#include "hoikit/detect/keypoints_json.h"

#include <cassert>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace hoikit::detect {
namespace {

// v rounded to `per_unit` steps per unit (a power of ten). Dividing by the power of
// ten gives the double nearest the decimal, which prints in its short form.
double Round(double v, double per_unit) {
  assert(std::isfinite(v));
  const double r = std::round(v * per_unit) / per_unit;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

}  // namespace

std::string KeypointFrameToJsonLine(const KeypointFrame& frame) {
  nlohmann::ordered_json j;
  j["frame"] = frame.frame;
  j["camera"] = frame.camera;
  j["t"] = Round(frame.t, 1e6);
  j["hands"] = nlohmann::ordered_json::array();
  for (const HandDetection& hand : frame.hands) {
    nlohmann::ordered_json h;
    h["side"] = std::string(HandSideName(hand.side));
    h["score"] = Round(hand.score, 1e4);
    auto& kps = h["keypoints"] = nlohmann::ordered_json::array();
    for (const Keypoint2D& k : hand.keypoints) {
      kps.push_back(
          {Round(k.pixel.x(), 1e3), Round(k.pixel.y(), 1e3), Round(k.score, 1e4)});
    }
    if (hand.world) {
      auto& world = h["world"] = nlohmann::ordered_json::array();
      for (const Eigen::Vector3d& p : *hand.world) {
        world.push_back({Round(p.x(), 1e5), Round(p.y(), 1e5), Round(p.z(), 1e5)});
      }
    }
    j["hands"].push_back(std::move(h));
  }
  return j.dump();
}

}  // namespace hoikit::detect
