#include "hoikit/detect/chessboard_detector_choice.h"

#include <algorithm>

#include "hoikit/core/check.h"

namespace hoikit {

void ChessboardChoiceOptions::Check() const {
  HOIKIT_CHECK_OPTION(ChessboardChoiceOptions, max_classic_misses,
                      max_classic_misses >= 1);
  HOIKIT_CHECK_OPTION(ChessboardChoiceOptions, batch_size, batch_size >= 1);
}

ChessboardDetectorChoice::ChessboardDetectorChoice(ChessboardDetector requested,
                                                   const ChessboardChoiceOptions& options)
    : options_(options), current_(requested) {
  options_.Check();
}

std::size_t ChessboardDetectorChoice::NextBatch(std::size_t remaining) const {
  if (current_ != ChessboardDetector::kAuto) {
    return remaining;
  }
  return std::min(remaining, static_cast<std::size_t>(options_.batch_size));
}

void ChessboardDetectorChoice::Record(const ChessboardOutcome& outcome) {
  if (current_ != ChessboardDetector::kAuto || !outcome.ClassicMissed()) {
    return;
  }
  if (++classic_misses_ >= options_.max_classic_misses) {
    current_ = ChessboardDetector::kSectorBased;
    switched_ = true;
  }
}

}  // namespace hoikit
