#include "hoikit/acquire/dropped_frames.h"

#include <fmt/format.h>

#include "hoikit/core/check.h"
#include "hoikit/core/random.h"

namespace hoikit {
namespace {

class DroppingCamera final : public CameraSource {
 public:
  DroppingCamera(std::unique_ptr<CameraSource> camera, double rate, std::uint64_t seed)
      : camera_(std::move(camera)), rate_(rate), seed_(seed) {
    for (const char c : camera_->Name()) seed_ = Mix64(seed_ ^ static_cast<unsigned char>(c));
  }
  const std::string& Name() const override { return camera_->Name(); }
  std::string Describe() const override {
    return fmt::format("{} (dropping {:.0f} % of frames)", camera_->Describe(), rate_ * 100);
  }
  cv::Mat Grab(const FrameRequest& request) override {
    cv::Mat frame = camera_->Grab(request);
    const std::uint64_t h =
        Mix64(seed_ ^ Mix64(static_cast<std::uint64_t>(request.kind) * 1000003ULL +
                            static_cast<std::uint64_t>(request.index) * 7919ULL +
                            static_cast<std::uint64_t>(request.attempt)));
    const double u = static_cast<double>(h >> 11) * 0x1.0p-53;
    return u < rate_ ? cv::Mat() : frame;
  }

 private:
  std::unique_ptr<CameraSource> camera_;
  double rate_;
  std::uint64_t seed_;
};

}  // namespace

std::unique_ptr<CameraSource> WithDroppedFrames(std::unique_ptr<CameraSource> camera,
                                                double rate, std::uint64_t seed) {
  HOIKIT_CHECK_OPTION(WithDroppedFrames, rate, rate >= 0 && rate < 1);
  if (rate == 0) return camera;
  return std::make_unique<DroppingCamera>(std::move(camera), rate, seed);
}

}  // namespace hoikit
