// A progress bar on stderr for long loops. It draws only when stderr is a terminal and
// logging is not quiet, so logs and CI output stay clean. Thread-safe: Tick() may be
// called from parallel workers. The bar ends its line when `total` is reached (or at
// destruction), so a later bar starts on a line of its own.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace hoikit {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Tick(std::size_t n = 1);
  std::size_t done() const { return done_; }

 private:
  void Draw(bool final);

  std::string label_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  bool enabled_;
  std::mutex mutex_;
  bool finished_ = false;  // the final line (at `total`) is drawn; guarded by mutex_
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace hoikit
