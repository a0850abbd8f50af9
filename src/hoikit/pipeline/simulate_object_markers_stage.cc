#include "hoikit/pipeline/simulate_object_markers_stage.h"

#include <vector>

#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/calibration/surveyed_points_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"

namespace hoikit {

ObjectMarkersSummary WriteObjectMarkersWorld(const std::filesystem::path& root,
                                             const SurfaceMarkersWorldOptions& options) {
  const SurfaceMarkersWorld world = MakeSurfaceMarkersWorld(options);
  std::filesystem::create_directories(root);
  ObjectMarkersSummary summary;
  summary.world = options;
  summary.faces = static_cast<int>(world.mesh.faces.cols());
  summary.mesh = root / "object.ply";
  summary.markers = root / "markers.csv";
  summary.truth = root / "truth.yaml";
  PlyMesh ply;
  ply.comment = "hoikit simulate object-markers: shape " + options.shape + ", metres";
  for (int v = 0; v < world.mesh.vertices.cols(); ++v) {
    ply.vertices.push_back(world.mesh.vertices.col(v));
  }
  for (int f = 0; f < world.mesh.faces.cols(); ++f) {
    ply.faces.push_back({world.mesh.faces(0, f), world.mesh.faces(1, f), world.mesh.faces(2, f)});
  }
  WritePlyAscii(summary.mesh, ply);
  std::vector<SurveyedPoint> markers;
  for (int k = 0; k < world.in_body.cols(); ++k) markers.push_back({k, world.in_body.col(k)});
  WriteSurveyedPointsCsv(summary.markers, markers);
  PoseSequence truth;
  truth.transform = "object_from_body";
  truth.num_steps = 1;
  truth.Set(0, world.object_from_body);
  WritePosesYaml(summary.truth, truth);
  return summary;
}

}  // namespace hoikit
