// Which chessboard detector a camera's next images get (chessboard_detection.h), decided
// from what the detector did on the camera's earlier images.
//
// kAuto tries the fast global-threshold classic search on every image and SB where it
// finds nothing. A camera whose views classic keeps missing (small boards in a small
// image, blur, uneven light) pays the classic try on every image for nothing, so after
// `max_classic_misses` boards that classic missed and SB then found, the camera's
// remaining images go to SB alone. Views without a whole board (cut by the border, or
// none) fail both detectors and do not count: they say nothing about which detector
// suits the camera, and the global-threshold try costs ~10 ms on them.
//
// The images are decided in batches (`batch_size` per camera, in the order given) so
// that detection stays parallel and the outcome does not depend on the number of
// threads or on timing: a camera switches after the batch in which it reached the
// limit. The rule counts boards, not seconds, for the same reason: with a time budget
// the corners written would depend on the machine's load.
//
// Measured (docs/calibration.md, "Corner detection"; `hoikit calibrate` on the
// board-rig sessions, 4 cameras x 48 views, against --detector sb): at 640x360 the
// classic try finds 102 of the 151 boards, every camera switches (after 1-12 classic
// boards), the corners and the rig are sb's own and the CPU time the same (9.5-11.3 s
// against 10.4-13.0 s); at 960x540 only cam3 switches (after 17 boards), classic finds
// 137 of the 151 boards used and one more than sb, at 7.5-7.8 s of CPU against
// 10.8-14.7 s. On OpenCV's stereo sample classic finds all 26 boards.
#pragma once

#include <cstddef>

#include "hoikit/detect/chessboard_detection.h"

namespace hoikit {

struct ChessboardChoiceOptions {
  // A camera uses SB alone once classic has missed this many of its boards (≥ 1).
  int max_classic_misses = 2;
  // Images of a camera detected before the choice is revisited (≥ 1): smaller reacts
  // sooner, larger waits less between batches.
  int batch_size = 4;

  void Check() const;
};

// One camera's choice; not thread-safe (the caller records a batch's outcomes after
// the batch).
class ChessboardDetectorChoice {
 public:
  // `requested`: the detector the user asked for; only kAuto is ever switched.
  ChessboardDetectorChoice(ChessboardDetector requested,
                           const ChessboardChoiceOptions& options);

  // The detector for the camera's next batch.
  ChessboardDetector Current() const { return current_; }
  // How many images the next batch holds: batch_size while the choice may still change,
  // else all that remain (`remaining`).
  std::size_t NextBatch(std::size_t remaining) const;
  // What the detector did on one image of the batch, in the images' order.
  void Record(const ChessboardOutcome& outcome);

  int classic_misses() const { return classic_misses_; }
  // True once the camera went from kAuto to SB alone.
  bool Switched() const { return switched_; }

 private:
  ChessboardChoiceOptions options_;
  ChessboardDetector current_;
  int classic_misses_ = 0;
  bool switched_ = false;
};

}  // namespace hoikit
