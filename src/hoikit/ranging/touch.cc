#include "hoikit/ranging/touch.h"

#include <algorithm>

#include "hoikit/core/check.h"

namespace hoikit {

void TouchOptions::Check() const {
  HOIKIT_CHECK_OPTION(TouchOptions, press_distance, press_distance > 0);
  HOIKIT_CHECK_OPTION(TouchOptions, release_distance, release_distance > press_distance);
  HOIKIT_CHECK_OPTION(TouchOptions, hover_distance, hover_distance > release_distance);
  HOIKIT_CHECK_OPTION(TouchOptions, hold_frames, hold_frames >= 0);
}

std::string_view TouchStateName(TouchState state) {
  switch (state) {
    case TouchState::kAway:
      return "away";
    case TouchState::kHover:
      return "hover";
    case TouchState::kPressed:
      return "pressed";
  }
  return "away";
}

std::string_view TouchEventName(TouchEvent event) {
  switch (event) {
    case TouchEvent::kHoverStart:
      return "hover_start";
    case TouchEvent::kPress:
      return "press";
    case TouchEvent::kRelease:
      return "release";
    case TouchEvent::kHoverEnd:
      return "hover_end";
  }
  return "hover_start";
}

TouchTracker::TouchTracker(const TouchOptions& options) : options_(options) {
  options_.Check();
}

std::vector<TouchEvent> TouchTracker::Update(std::optional<double> distance) {
  std::vector<TouchEvent> events;
  if (!distance) {
    if (++missing_ <= options_.hold_frames) return events;
    if (state_ == TouchState::kPressed) events.push_back(TouchEvent::kRelease);
    if (state_ != TouchState::kAway) events.push_back(TouchEvent::kHoverEnd);
    state_ = TouchState::kAway;
    return events;
  }
  missing_ = 0;
  const double d = *distance;
  switch (state_) {
    case TouchState::kAway:
      if (d < options_.hover_distance) {
        events.push_back(TouchEvent::kHoverStart);
        state_ = TouchState::kHover;
        if (d < options_.press_distance) {
          events.push_back(TouchEvent::kPress);
          state_ = TouchState::kPressed;
        }
      }
      break;
    case TouchState::kHover:
      if (d < options_.press_distance) {
        events.push_back(TouchEvent::kPress);
        state_ = TouchState::kPressed;
      } else if (d > options_.hover_distance) {
        events.push_back(TouchEvent::kHoverEnd);
        state_ = TouchState::kAway;
      }
      break;
    case TouchState::kPressed:
      if (d > options_.release_distance) {
        events.push_back(TouchEvent::kRelease);
        state_ = TouchState::kHover;
        if (d > options_.hover_distance) {
          events.push_back(TouchEvent::kHoverEnd);
          state_ = TouchState::kAway;
        }
      }
      break;
  }
  return events;
}

Eigen::Vector2d CursorFromPixel(const Eigen::Vector2d& pixel, int width, int height) {
  return {std::clamp(pixel.x() / std::max(1, width - 1), 0.0, 1.0),
          std::clamp(pixel.y() / std::max(1, height - 1), 0.0, 1.0)};
}

}  // namespace hoikit
