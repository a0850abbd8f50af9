#include "hoikit/core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <utility>

#include "hoikit/core/logging.h"

namespace hoikit {

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(!IsQuiet() && isatty(STDERR_FILENO) == 1 && total > 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (enabled_ && !finished_) Draw(true);
}

void Progress::Tick(std::size_t n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  if (now - last_draw_ < std::chrono::milliseconds(100) && done_ < total_) return;
  last_draw_ = now;
  if (finished_) return;
  finished_ = done_ >= total_;
  Draw(finished_);
}

void Progress::Draw(bool final) {
  constexpr int kWidth = 30;
  const std::size_t done = std::min<std::size_t>(done_, total_);
  const int filled = static_cast<int>(kWidth * done / total_);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %zu/%zu %.1fs%s", label_.c_str(), bar.c_str(), done,
               total_, seconds, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace hoikit
