#include "hoikit/core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <memory>
#include <mutex>

namespace hoikit {
namespace {
std::mutex g_mutex;
std::unique_ptr<tbb::global_control> g_control;
int g_num_threads = 0;
}  // namespace

void SetNumThreads(int num_threads) {
  std::lock_guard lock(g_mutex);
  g_num_threads = num_threads > 0 ? num_threads : 0;
  g_control.reset();
  if (g_num_threads > 0) {
    g_control = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, g_num_threads);
  }
}

int NumThreads() {
  std::lock_guard lock(g_mutex);
  return g_num_threads > 0 ? g_num_threads : tbb::info::default_concurrency();
}

void ParallelFor(std::size_t begin, std::size_t end,
                 const std::function<void(std::size_t)>& body) {
  if (begin >= end) return;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                    });
}

}  // namespace hoikit
