// Floating touch: a hand-to-lens distance stream becomes hover / press / release
// events with hysteresis, and the index fingertip becomes a 2D cursor.
//
// States: away (farther than hover_distance), hover, pressed. A press happens when the
// distance falls below press_distance; the release only when it rises above
// release_distance (> press_distance), so noise around the threshold does not chatter.
// A frame without a distance keeps the state for at most `hold_frames` frames, then
// releases (a lost hand must not stay pressed).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

namespace hoikit {

struct TouchOptions {
  double hover_distance = 0.60;    // metres
  double press_distance = 0.30;    // metres
  double release_distance = 0.33;  // metres; hysteresis above press_distance
  int hold_frames = 5;
  void Check() const;
};

enum class TouchState { kAway, kHover, kPressed };
enum class TouchEvent { kHoverStart, kPress, kRelease, kHoverEnd };

std::string_view TouchStateName(TouchState state);  // "away", "hover", "pressed"
std::string_view TouchEventName(TouchEvent event);  // "hover_start", "press", ...

class TouchTracker {
 public:
  explicit TouchTracker(const TouchOptions& options = {});
  // Advances one frame; returns the events it caused, in order.
  std::vector<TouchEvent> Update(std::optional<double> distance);
  TouchState state() const { return state_; }

 private:
  TouchOptions options_;
  TouchState state_ = TouchState::kAway;
  int missing_ = 0;
};

// Cursor in [0, 1]²: the pixel divided by the image size, clamped.
Eigen::Vector2d CursorFromPixel(const Eigen::Vector2d& pixel, int width, int height);

}  // namespace hoikit
