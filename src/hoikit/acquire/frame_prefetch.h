// A FrameStream that reads another one on a second thread, at most `capacity` frames
// ahead (frame_stream.h "prefetch"): the caller's Next() takes a frame that is already
// decoded. Errors the inner stream throws are handed over in order, at the frame where
// they happened. The thread stops when the stream ends or the object is destroyed.
#pragma once

#include <memory>

#include "hoikit/acquire/frame_stream.h"

namespace hoikit {

std::unique_ptr<FrameStream> PrefetchFrames(std::unique_ptr<FrameStream> inner,
                                            int capacity);

}  // namespace hoikit
