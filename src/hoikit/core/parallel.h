// Parallel loops over TBB. The thread count is process-wide (CLI --threads N); 0 means
// all cores.
#pragma once

#include <cstddef>
#include <functional>

namespace hoikit {

// Limits every later ParallelFor to `num_threads` workers (0 = all cores).
void SetNumThreads(int num_threads);
int NumThreads();

// Calls body(i) for i in [begin, end), in parallel, each index exactly once. The first
// exception thrown by a body is rethrown on the calling thread after the loop stops.
void ParallelFor(std::size_t begin, std::size_t end,
                 const std::function<void(std::size_t)>& body);

}  // namespace hoikit
