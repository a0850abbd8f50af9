#include "hoikit/pipeline/track_outputs.h"

#include <algorithm>
#include <cmath>

#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/meshlab_project.h"
#include "hoikit/io/tracking/pose_yaml.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

PoseQuality Quality(const BodyPoseResult& r) {
  PoseQuality q{r.num_cameras, r.num_markers, r.rms_px};
  if (r.has_covariance()) {
    q.rot_sigma_deg = r.rot_sigma_deg();
    q.trans_sigma_mm = r.trans_sigma_mm();
  }
  return q;
}

// A body-frame box bounding the markers symmetrically about the body's origin: the
// session holds no meshes, and the object and the cube-like fingertips are boxes
// centred on their frames with markers on their faces (seed 004 §4.2-4.3).
PlyMesh BodyMesh(const MarkerMap& markers, const std::string& name) {
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  for (const Marker& m : markers) {
    for (const Eigen::Vector3d& c : m.corners_in_body) half = half.cwiseMax(c.cwiseAbs());
  }
  PlyMesh mesh = CuboidPlyMesh(-half, half);
  mesh.comment =
      "hoikit track: " + name + ", box bounding its markers, metres, " + name + " frame";
  return mesh;
}

}  // namespace

const Rigid3d* FingerPoseToWrite(const TrackResult& result, const StepTrack& step,
                                 std::size_t f, bool rigid_grasp_poses) {
  if (rigid_grasp_poses && f < result.grasp.size() && result.grasp[f].rigid &&
      result.grasp[f].joint.ok) {
    return step.object.ok ? &result.grasp[f].joint.ref_from_body : nullptr;
  }
  if (f < step.fingers.size() && step.fingers[f].ok)
    return &step.fingers[f].ref_from_body;
  return nullptr;
}

void WriteTrackOutputs(const SessionLayout& layout, const TrackInput& input,
                       bool rigid_grasp_poses, TrackStageSummary* summary) {
  const SessionFiles results = layout.Results();
  const TrackResult& result = summary->result;

  PoseSequence object;
  object.transform = "box_from_object";
  object.num_steps = summary->steps_total;
  PoseSequence fingers;
  fingers.transform = "object_from_finger";
  fingers.num_steps = summary->steps_total;
  fingers.parts = input.fingers;
  std::vector<ContactRow> contacts;
  for (const StepTrack& step : result.steps) {
    if (step.step < 0 || step.step >= summary->steps_total) continue;
    if (step.object.ok) {
      object.Set(step.step, step.object.ref_from_body);
      object.quality[{step.step, ""}] = Quality(step.object);
    }
    for (std::size_t f = 0; f < input.fingers.size(); ++f) {
      const Rigid3d* pose = FingerPoseToWrite(result, step, f, rigid_grasp_poses);
      if (pose == nullptr) continue;
      fingers.Set(step.step, input.fingers[f], *pose);
      const BodyPoseResult& r = step.fingers[f];
      if (r.ok) fingers.quality[{step.step, input.fingers[f]}] = Quality(r);
    }
  }
  for (const ContactPoint& c : summary->contacts) {
    int cameras = 0;
    for (const StepTrack& step : result.steps) {
      if (step.step != c.step) continue;
      for (std::size_t f = 0; f < input.fingers.size(); ++f) {
        if (input.fingers[f] == c.finger && step.fingers[f].ok) {
          cameras = step.fingers[f].num_cameras;
        }
      }
    }
    contacts.push_back(
        {c.step, c.finger, c.point_in_object, c.normal_in_object, cameras});
  }
  WritePosesYaml(results.ObjectPoses(), object);
  WritePosesYaml(results.FingertipPoses(), fingers);
  WriteContactsCsv(results.Contacts(), contacts);
  summary->outputs.push_back(results.ObjectPoses());
  summary->outputs.push_back(results.FingertipPoses());
  summary->outputs.push_back(results.Contacts());

  // Meshes and the MeshLab scene: one layer per body and tracked step.
  const fs::path meshes = results.dir / "meshes";
  WritePlyAscii(meshes / "object.ply", BodyMesh(input.object_markers, "object"));
  summary->outputs.push_back(meshes / "object.ply");
  for (const std::string& finger : input.fingers) {
    const fs::path path = meshes / (finger + ".ply");
    WritePlyAscii(path, BodyMesh(input.fingertip_markers.Part(finger), finger));
    summary->outputs.push_back(path);
  }
  std::vector<MeshLabLayer> layers;
  bool first = true;
  for (const StepTrack& step : result.steps) {
    if (!step.object.ok) continue;
    const std::string key = StepKey(step.step);
    layers.push_back(
        {key + " object", "meshes/object.ply", step.object.ref_from_body, first});
    for (std::size_t f = 0; f < input.fingers.size(); ++f) {
      const Rigid3d* pose = FingerPoseToWrite(result, step, f, rigid_grasp_poses);
      if (pose == nullptr) continue;
      layers.push_back({key + " " + input.fingers[f],
                        "meshes/" + input.fingers[f] + ".ply",
                        step.object.ref_from_body * *pose, first});
    }
    first = false;
  }
  WriteMeshLabProject(layout.Scene(), layers);
  summary->outputs.push_back(layout.Scene());
  summary->outputs.push_back(TrackSummaryPath(layout));
}

fs::path TrackSummaryPath(const SessionLayout& layout) {
  return layout.Results().dir / "track_summary.json";
}

}  // namespace hoikit
