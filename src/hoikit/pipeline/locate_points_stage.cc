#include "hoikit/pipeline/locate_points_stage.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/calibration/surveyed_points_csv.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

// Stems of the files in `folder` ending in `extension`, sorted.
std::vector<std::string> Stems(const fs::path& folder, const std::string& extension) {
  if (!fs::is_directory(folder)) {
    ThrowBadInput("not a folder", {folder.string()},
                  "pass the folder that holds one file per camera");
  }
  std::vector<std::string> stems;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) {
      stems.push_back(entry.path().stem().string());
    }
  }
  std::sort(stems.begin(), stems.end());
  return stems;
}

}  // namespace

void LocatePointsOptions::Check() const {
  if (points.empty()) ThrowUsage("--points is required");
  if (pixels.empty()) ThrowUsage("--pixels is required");
  if (intrinsics.empty()) ThrowUsage("--intrinsics is required");
  if (out.empty()) ThrowUsage("--out is required");
  pnp.Check();
}

int LocatePointsSummary::NumFailed() const {
  return static_cast<int>(std::count_if(cameras.begin(), cameras.end(),
                                        [](const LocatedCamera& c) { return !c.pose.ok; }));
}

LocatePointsSummary LocateFromPoints(const LocatePointsOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  LocatePointsSummary summary;
  const std::vector<SurveyedPoint> points = ReadSurveyedPointsCsv(options.points);
  summary.points = static_cast<int>(points.size());
  const std::vector<std::string> names = Stems(options.intrinsics, ".yaml");
  if (names.empty()) {
    ThrowBadInput("no camera intrinsics (<camera>.yaml) in the folder",
                  {options.intrinsics.string()}, "run hoikit calibrate first");
  }
  const std::vector<std::string> annotated = Stems(options.pixels, ".csv");
  const std::set<std::string> with_intrinsics(names.begin(), names.end());
  for (const std::string& name : annotated) {
    if (!with_intrinsics.count(name)) {
      summary.warnings.push_back("pixels of camera " + name + " ignored: no " +
                                 (options.intrinsics / (name + ".yaml")).string());
    }
  }
  RigFile rig;
  rig.frame = "world";
  for (const std::string& name : names) {
    LocatedCamera located;
    located.name = name;
    const Intrinsics intrinsics = ReadIntrinsicsYaml(options.intrinsics / (name + ".yaml"));
    const fs::path pixels = options.pixels / (name + ".csv");
    if (!fs::exists(pixels)) {
      located.pose.failure = "no annotations (" + pixels.string() + " does not exist)";
    } else {
      const std::vector<PointAnnotation> annotations = ReadPointAnnotationsCsv(pixels);
      located.pose =
          LocateFromSurveyedPoints(intrinsics.camera, points, annotations, options.pnp);
    }
    if (located.pose.ok) {
      rig.rig.cameras.push_back({name, intrinsics.camera, located.pose.cam_from_world});
    }
    summary.cameras.push_back(std::move(located));
  }
  if (rig.rig.cameras.empty()) {
    std::string why;
    for (const LocatedCamera& c : summary.cameras) {
      why += (why.empty() ? "" : "; ") + c.name + ": " + c.pose.failure;
    }
    ThrowBadInput("no camera could be located (" + why + ")", {options.pixels.string()});
  }
  WriteRigYaml(options.out, rig);
  summary.output = options.out;
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hoikit
