// Wall time of a stage or a part of one, for the summaries' timing fields.
#pragma once

#include <chrono>

namespace hoikit {

// Seconds of wall time since `start`.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace hoikit
