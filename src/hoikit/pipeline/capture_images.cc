#include "hoikit/pipeline/capture_images.h"

#include <fmt/format.h>

#include <map>
#include <system_error>

#include "hoikit/core/error.h"
#include "hoikit/io/base/image_file.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

// Files named in one warning before "and N more".
constexpr std::size_t kMaxNamed = 6;

std::string JoinFiles(const std::vector<std::string>& paths) {
  std::string out;
  for (std::size_t i = 0; i < paths.size() && i < kMaxNamed; ++i) {
    out += (i ? ", " : "") + paths[i];
  }
  if (paths.size() > kMaxNamed)
    out += fmt::format(" and {} more", paths.size() - kMaxNamed);
  return out;
}

}  // namespace

cv::Mat ReadCaptureImage(const fs::path& path, const std::string& name,
                         const Camera& camera, CaptureImageRecord* record) {
  record->path = path.string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    record->skipped = "no such file";
    return {};
  }
  if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) == 0 && !ec) {
    record->skipped = "an empty file (0 bytes)";
    return {};
  }
  cv::Mat gray = ReadImage(path, ImageColour::kGray);
  if (gray.empty()) {
    record->skipped = "cannot be decoded as an image";
    return {};
  }
  record->width = gray.cols;
  record->height = gray.rows;
  if (camera.width > 0 && camera.height > 0 &&
      (gray.cols != camera.width || gray.rows != camera.height)) {
    record->skipped =
        fmt::format("{}x{} pixels, but camera {} is calibrated for {}x{}", gray.cols,
                    gray.rows, name, camera.width, camera.height);
    return {};
  }
  return gray;
}

void RequireCaptureImages(const SessionLayout& layout, int num_steps,
                          const std::vector<std::string>& cameras) {
  std::error_code ec;
  for (int step = 0; step < num_steps; ++step) {
    for (const std::string& camera : cameras) {
      if (fs::exists(layout.CaptureImage(step, camera), ec)) return;
    }
  }
  ThrowBadInput(
      fmt::format("no capture images: none of step_000 .. {} has an image of {}",
                  StepName(std::max(0, num_steps - 1)), JoinFiles(cameras)),
      {layout.CaptureDir().string()},
      "the images go to capture/step_NNN/<camera>.png (docs/formats.md)");
}

std::vector<std::string> CaptureImageWarnings(
    const std::vector<CaptureImageRecord>& records, const SessionSpec& spec,
    const SessionLayout& layout) {
  std::map<std::string, std::vector<std::string>> by_reason;
  std::vector<std::string> reasons;  // first-seen order
  const CaptureImageRecord* first_other_size = nullptr;
  int other_size = 0;
  for (const CaptureImageRecord& r : records) {
    if (!r.skipped.empty()) {
      auto [it, added] = by_reason.try_emplace(r.skipped);
      if (added) reasons.push_back(r.skipped);
      it->second.push_back(r.path);
    } else if (r.width != spec.image_width || r.height != spec.image_height) {
      if (other_size++ == 0) first_other_size = &r;
    }
  }
  std::vector<std::string> warnings;
  for (const std::string& reason : reasons) {
    const std::vector<std::string>& paths = by_reason[reason];
    warnings.push_back(fmt::format("skipped {} capture image{} ({}): {}", paths.size(),
                                   paths.size() == 1 ? "" : "s", reason,
                                   JoinFiles(paths)));
  }
  if (first_other_size != nullptr) {
    warnings.push_back(fmt::format(
        "{}: image_width x image_height is {}x{}, but {} capture image{} differ{} "
        "(first: {}, {}x{}); the calibration's size was used",
        layout.SessionYaml().string(), spec.image_width, spec.image_height, other_size,
        other_size == 1 ? "" : "s", other_size == 1 ? "s" : "", first_other_size->path,
        first_other_size->width, first_other_size->height));
  }
  return warnings;
}

int NumUsedImages(const std::vector<CaptureImageRecord>& records) {
  int used = 0;
  for (const CaptureImageRecord& r : records)
    used += !r.path.empty() && r.skipped.empty();
  return used;
}

}  // namespace hoikit
