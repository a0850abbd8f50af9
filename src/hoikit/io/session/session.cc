#include "hoikit/io/session/session.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"

namespace hoikit {
namespace fs = std::filesystem;

std::string IndexName(int index) {
  std::string digits = std::to_string(index);
  if (index >= 0 && digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return digits;
}

std::string StepName(int step) { return "step_" + IndexName(step); }

fs::path SessionFiles::Intrinsics(const std::string& camera) const {
  return dir / "intrinsics" / (camera + ".yaml");
}
fs::path SessionFiles::Rig() const { return dir / "rig.yaml"; }
fs::path SessionFiles::ObjectPoses() const { return dir / "object_poses.yaml"; }
fs::path SessionFiles::FingertipPoses() const { return dir / "fingertip_poses.yaml"; }
fs::path SessionFiles::MassProperties() const { return dir / "mass_properties.yaml"; }
fs::path SessionFiles::Contacts() const { return dir / "contacts.csv"; }

fs::path SessionLayout::SessionYaml() const { return root / "session.yaml"; }
fs::path SessionLayout::MarkersDir() const { return root / "markers"; }
fs::path SessionLayout::BoxMarkers() const { return MarkersDir() / "box.csv"; }
fs::path SessionLayout::ObjectMarkers() const { return MarkersDir() / "object.csv"; }
fs::path SessionLayout::FingertipMarkers() const {
  return MarkersDir() / "fingertips.csv";
}

fs::path SessionLayout::CalibDir(const std::string& camera) const {
  return root / "calib" / camera;
}
fs::path SessionLayout::CalibImage(const std::string& camera, int view) const {
  return CalibDir(camera) / (IndexName(view) + ".png");
}

fs::path SessionLayout::CaptureDir() const { return root / "capture"; }
fs::path SessionLayout::StepDir(int step) const { return CaptureDir() / StepName(step); }
fs::path SessionLayout::CaptureImage(int step, const std::string& camera) const {
  return StepDir(step) / (camera + ".png");
}
fs::path SessionLayout::Forces() const { return CaptureDir() / "forces.csv"; }

SessionFiles SessionLayout::GroundTruth() const { return {root / "ground_truth"}; }
SessionFiles SessionLayout::Results() const { return {root / "results"}; }

fs::path SessionLayout::TrueCalibCorners(const std::string& camera, int view) const {
  return root / "ground_truth" / "calib" / camera / (IndexName(view) + ".csv");
}
fs::path SessionLayout::TrueCaptureCorners(int step, const std::string& camera) const {
  return root / "ground_truth" / "capture" / StepName(step) / (camera + ".csv");
}
fs::path SessionLayout::TrueBoardPoses(const std::string& camera) const {
  return root / "ground_truth" / "calib" / camera / "board_poses.yaml";
}
fs::path SessionLayout::TrueContactForces() const {
  return root / "ground_truth" / "contact_forces.csv";
}
fs::path SessionLayout::ObjectConfig() const { return root / "object.yaml"; }
fs::path SessionLayout::Scene() const { return Results().dir / "scene.mlp"; }

std::vector<fs::path> SessionLayout::ListCalibImages(const std::string& camera) const {
  static const std::set<std::string> kExtensions = {".png", ".jpg",  ".jpeg",
                                                    ".tif", ".tiff", ".bmp"};
  std::vector<fs::path> images;
  std::error_code ec;
  for (fs::directory_iterator it(CalibDir(camera), ec), end; !ec && it != end;
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (kExtensions.count(ext)) images.push_back(it->path());
  }
  std::sort(images.begin(), images.end());
  return images;
}

std::vector<int> SessionLayout::ListSteps() const {
  std::vector<int> steps;
  std::error_code ec;
  for (fs::directory_iterator it(CaptureDir(), ec), end; !ec && it != end;
       it.increment(ec)) {
    if (!it->is_directory(ec)) continue;
    const std::string name = it->path().filename().string();
    if (name.rfind("step_", 0) != 0 || name.size() > 14) continue;
    const std::string digits = name.substr(5);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(),
                                       [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    const int step = std::stoi(digits);
    if (StepName(step) == name) steps.push_back(step);
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

void CheckCameraNames(const std::vector<std::string>& cameras, const std::string& field) {
  const auto fail = [&field](const std::string& what) {
    ThrowBadInput(what, {"", 0, field});
  };
  if (cameras.empty()) fail("a session needs at least one camera");
  std::set<std::string> names;
  for (const std::string& c : cameras) {
    if (!IsPlainName(c)) {
      fail("camera name '" + c + "' must be a plain name (letters, digits, _ and -)");
    }
    if (!names.insert(c).second) fail("camera '" + c + "' appears twice");
  }
}

void SessionSpec::Check() const {
  const auto fail = [](const std::string& what, const std::string& field) {
    ThrowBadInput(what, {"", 0, field});
  };
  CheckCameraNames(cameras, "cameras");
  if (image_width <= 0 || image_height <= 0) {
    fail("the image size must be positive",
         image_width <= 0 ? "image_width" : "image_height");
  }
  if (aruco_dictionary.empty())
    fail("missing ArUco dictionary name", "markers.aruco_dictionary");
  if (!std::isfinite(marker_side_m) || marker_side_m <= 0) {
    fail("the marker side must be a positive number of metres", "markers.marker_side_m");
  }
  try {
    board.Check();
  } catch (const Error& e) {
    fail(e.message(), e.where().field.empty() ? "board" : e.where().field);
  }
  if (calib_views < 0) fail("must not be negative", "calib_views");
  if (num_steps < 0) fail("must not be negative", "capture.num_steps");
  if (!std::isfinite(step_rotation_rad)) {
    fail("must be a finite number of radians", "capture.step_rotation_rad");
  }
  std::set<std::string> fingers;
  for (const std::string& f : fingertips) {
    if (!IsPlainName(f)) {
      fail("fingertip '" + f +
               "' is not a plain name (letters, digits, _ and -, starting with a "
               "letter or _)",
           "fingertips");
    }
    if (!fingers.insert(f).second) fail("fingertip '" + f + "' appears twice", "fingertips");
  }
}

}  // namespace hoikit
