// The capture images of the locate and track stages (capture/step_NNN/<camera>.png,
// io/session/session.h), read with the checks a user expects: an image that is
// missing, an empty file, cannot be decoded or has another size than its camera's
// calibration is skipped with the reason; images whose size differs from session.yaml's
// image_width x image_height are reported; a session with no capture image at all is
// an error, not an empty result.
#pragma once

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/io/session/session.h"

namespace hoikit {

// What reading one capture image found.
struct CaptureImageRecord {
  std::string path;
  int width = 0, height = 0;  // pixels, as decoded (0 when not decoded)
  std::string skipped;        // why the image is not used; empty when it is
};

// The image at `path` as 8-bit grey for a camera calibrated at camera.width x
// camera.height pixels (no size check when either is 0), and what was found in
// *record. An empty cv::Mat when record->skipped says why: "no such file", "an empty
// file (0 bytes)", "cannot be decoded as an image", or "WxH pixels, but camera NAME is
// calibrated for WxH" (the intrinsics would map its pixels to wrong rays).
cv::Mat ReadCaptureImage(const std::filesystem::path& path, const std::string& name,
                         const Camera& camera, CaptureImageRecord* record);

// Throws Error(kBadInput) naming SESSION/capture when not one capture image of
// `cameras` exists at steps 0 .. num_steps-1: a stage with nothing to work on.
void RequireCaptureImages(const SessionLayout& layout, int num_steps,
                          const std::vector<std::string>& cameras);

// One line per reason of the skipped images (up to 6 files named, then a count), and
// one when images that were used differ in size from session.yaml's (which names the
// file, the sizes and the first such image). Empty when all is well.
std::vector<std::string> CaptureImageWarnings(
    const std::vector<CaptureImageRecord>& records, const SessionSpec& spec,
    const SessionLayout& layout);

// The number of records of images that were used.
int NumUsedImages(const std::vector<CaptureImageRecord>& records);

}  // namespace hoikit
