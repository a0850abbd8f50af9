#include "hoikit/pipeline/image_heap.h"

#include <malloc.h>

#include <mutex>

namespace hoikit {

void RetainFreedImageMemory() {
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr int kMmapThresholdBytes = 32 << 20;
    constexpr int kTrimThresholdBytes = 128 << 20;
    mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
    mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
  });
}

}  // namespace hoikit
