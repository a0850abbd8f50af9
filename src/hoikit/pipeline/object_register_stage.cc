#include "hoikit/pipeline/object_register_stage.h"

#include <chrono>
#include <memory>
#include <numbers>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/io/calibration/surveyed_points_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"

namespace hoikit {
namespace {

constexpr const char* kTransform = "object_from_body";

// The algorithms' bad-input errors are about the files: name them.
template <typename Fn>
auto NamingFile(const std::filesystem::path& file, Fn&& fn) {
  try {
    return fn();
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::kBadInput) throw;
    ThrowBadInput(e.message(), {file.string()}, e.hint());
  }
}

}  // namespace

void ObjectRegisterOptions::Check() const {
  if (markers.empty()) ThrowUsage("--markers is required");
  if (mesh.empty()) ThrowUsage("--mesh is required");
  if (!(mesh_scale > 0.0)) ThrowUsage("mesh_scale must be > 0");
  registration.Check();
}

ObjectRegisterSummary RegisterObjectFromFiles(const ObjectRegisterOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  ObjectRegisterSummary summary;
  const std::vector<SurveyedPoint> points = ReadSurveyedPointsCsv(options.markers);
  Eigen::Matrix3Xd in_body(3, points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    summary.marker_ids.push_back(points[k].id);
    in_body.col(k) = points[k].in_world;
  }
  const TriangleMesh mesh = ReadPly(options.mesh.string(), options.mesh_scale);
  summary.mesh_faces = static_cast<int>(mesh.faces.cols());
  const std::unique_ptr<MeshSurface> surface_owner =
      NamingFile(options.mesh, [&] { return std::make_unique<MeshSurface>(mesh); });
  const MeshSurface& surface = *surface_owner;
  summary.closed = surface.closed();
  if (!summary.closed) {
    ThrowBadInput("the mesh is not closed (an edge without its opposite): the "
                  "penetration term of Eq. 1 needs an inside",
                  {options.mesh.string()});
  }
  if (!options.init.empty()) {
    const PoseSequence init = ReadPosesYaml(options.init);
    if (init.transform != kTransform) {
      ThrowBadInput("the initial pose's transform is \"" + init.transform + "\", not " +
                        kTransform,
                    {options.init.string()});
    }
    const Rigid3d* pose = init.Find(0);
    if (!pose) ThrowBadInput("no pose at step_000", {options.init.string()});
    summary.from_init = true;
    summary.registration.starts = 1;
    summary.registration.minima = 1;
    summary.registration.best = NamingFile(options.markers, [&] {
      return RegisterObject(surface, in_body, *pose, options.registration.local);
    });
    summary.registration.score =
        GatedScore(summary.registration.best, options.registration.local);
  } else {
    summary.registration = NamingFile(
        options.markers, [&] { return RegisterObjectGlobally(surface, in_body, options.registration); });
  }
  if (!options.out.empty()) {
    const ObjectRegistration& best = summary.registration.best;
    PoseSequence poses;
    poses.transform = kTransform;
    poses.num_steps = 1;
    poses.Set(0, best.object_from_body);
    PoseQuality quality;
    quality.num_markers = best.used_markers;
    if (best.determined) {
      quality.rot_sigma_deg = best.rotation_sigma * 180.0 / std::numbers::pi;
      quality.trans_sigma_mm = best.translation_sigma * 1e3;
    }
    poses.quality[{0, ""}] = quality;
    WritePosesYaml(options.out, poses);
    summary.output = options.out;
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hoikit
