// Keeps the memory freed between images for the next image instead of returning it
// to the kernel, for the stages that run OpenCV over many full-size images (track,
// calibrate).
//
// glibc hands blocks of more than the mmap threshold to mmap and gives the top of the
// heap back once more than the trim threshold lies free there. Both adapt upwards to
// what was freed, but cv::aruco::detectMarkers frees several image-sized buffers per
// call (one binarised image per adaptive-threshold window, the contours' copies), so
// every call lands in fresh pages again and the kernel zero-fills each of them on first
// touch. On this project's 2-core virtual machine that page-fault work was most of
// the detection: 80 images of 1920x1080 of the default box session, single-threaded,
// 5.6 s with glibc's defaults and 2.1 s with the thresholds below (the decoding itself
// 1.7 s either way); `hoikit track`'s system time fell from 2.15 s to 0.20 s.
//
// The cost is memory that stays with the process after a stage: at most the trim
// threshold per glibc arena (one per thread that allocates).
#pragma once

namespace hoikit {

// Raises glibc's mmap threshold to 32 MiB (its own adaptive ceiling) and its trim
// threshold to 128 MiB, once per process; later calls do nothing. Process-wide, so
// it is called by the stages named above, not by algorithms.
void RetainFreedImageMemory();

}  // namespace hoikit
