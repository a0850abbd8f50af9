// Keypoint JSON lines (hoikit's own), the imports from MediaPipe, OpenPose and
// COCO-WholeBody / MMPose, the first-hand-per-line reader and the fit truth.
#include "fuzz_harness.h"
#include "hoikit/io/base/json_documents.h"
#include "hoikit/io/hands/keypoint_import.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/io/ranging/fit_files.h"

namespace hoikit::fuzz {

int FuzzKeypoints(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path =
      ScratchFile({reinterpret_cast<const char*>(data) + 1, size - 1}, ".jsonl");
  return Refusable([&] {
    const int reader = data[0] % 6;
    if (reader == 0) {
      ReadKeypointsJsonl(path);
    } else if (reader == 1) {
      ReadFirstHandPerLine(path);
    } else if (reader == 2) {
      ReadRangingFitTruth(path);
    } else {
      KeypointImportOptions options;
      options.image_width = 640;
      options.image_height = 480;
      options.side = HandSide::kRight;
      const KeypointFormat format = reader == 3   ? KeypointFormat::kMediaPipe
                                    : reader == 4 ? KeypointFormat::kOpenPose
                                                  : KeypointFormat::kCocoWholeBody;
      ImportKeypoints(ReadJsonDocuments(path), format, options);
    }
  });
}

}  // namespace hoikit::fuzz
