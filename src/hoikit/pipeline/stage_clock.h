// Wall time of a stage or a part of one, for the summaries' timing fields.
#pragma once

#include <chrono>
#include <ctime>

namespace hoikit {

// Seconds of wall time since `start`.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU time of the whole process (every thread, user + system), seconds: the
// difference of two calls is what a stretch of work cost the machine, whatever
// the load (the wall time of a shared machine says little).
inline double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace hoikit
