#include "hoikit/pipeline/track_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/core/error.h"
#include "hoikit/geometry/rigid3.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/io/tracking/track_summary_json.h"
#include "hoikit/pipeline/track_outputs.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {


BodyTrackComparison CompareBody(const PoseSequence& truth, const PoseSequence& estimate,
                                const std::string& part) {
  BodyTrackComparison c;
  double rot_sq = 0.0, trans_sq = 0.0;
  for (const auto& [key, true_pose] : truth.poses) {
    if (key.second != part) continue;
    ++c.steps_total;
    const Rigid3d* pose = estimate.Find(key.first, part);
    if (pose == nullptr) continue;
    ++c.steps_tracked;
    const double rot = RotationDistance(*pose, true_pose) * kDegreesPerRadian;
    const double trans = TranslationDistance(*pose, true_pose) * 1e3;
    c.rot_err_deg_max = std::max(c.rot_err_deg_max, rot);
    c.trans_err_mm_max = std::max(c.trans_err_mm_max, trans);
    rot_sq += rot * rot;
    trans_sq += trans * trans;
    const PoseQuality* q = estimate.FindQuality(key.first, part);
    BodyTrackComparison::Step& step = c.steps.emplace_back();
    step.step = key.first;
    step.rot_err_deg = rot;
    step.trans_err_mm = trans;
    if (q != nullptr) {
      step.num_cameras = q->num_cameras;
      step.rot_sigma_deg = q->rot_sigma_deg;
      step.trans_sigma_mm = q->trans_sigma_mm;
    }
    if (q == nullptr || q->num_cameras >= 2) {
      ++c.steps_multiview;
      c.rot_err_deg_max_multiview = std::max(c.rot_err_deg_max_multiview, rot);
      c.trans_err_mm_max_multiview = std::max(c.trans_err_mm_max_multiview, trans);
    }
  }
  if (c.steps_tracked > 0) {
    c.rot_err_deg_rms = std::sqrt(rot_sq / c.steps_tracked);
    c.trans_err_mm_rms = std::sqrt(trans_sq / c.steps_tracked);
  }
  return c;
}

// The simulator's true contacts (step, finger) -> point, when the file exists.
std::map<std::pair<int, std::string>, Eigen::Vector3d> TrueContacts(
    const fs::path& path) {
  std::map<std::pair<int, std::string>, Eigen::Vector3d> contacts;
  std::error_code ec;
  if (!fs::exists(path, ec)) return contacts;
  for (const ContactForceRow& row : ReadContactForcesCsv(path)) {
    contacts[{row.step, row.finger}] = row.point_in_object;
  }
  return contacts;
}

}  // namespace

TrackComparison CompareTracking(const fs::path& session) {
  const SessionLayout layout(session);
  TrackComparison comparison;
  std::error_code ec;
  if (!fs::exists(layout.Results().ObjectPoses(), ec)) return comparison;
  comparison.has_results = true;
  const PoseSequence true_object = ReadPosesYaml(layout.GroundTruth().ObjectPoses());
  const PoseSequence object = ReadPosesYaml(layout.Results().ObjectPoses());
  comparison.object = CompareBody(true_object, object, "");

  const TrackSummaryReprojection reprojection =
      ReadTrackSummaryReprojection(TrackSummaryPath(layout));
  comparison.object.reproj_mean_px = reprojection.object_mean_px;

  const fs::path fingers_path = layout.Results().FingertipPoses();
  if (!fs::exists(fingers_path, ec)) return comparison;
  const PoseSequence true_fingers = ReadPosesYaml(layout.GroundTruth().FingertipPoses());
  const PoseSequence fingers = ReadPosesYaml(fingers_path);
  const auto true_contacts = TrueContacts(layout.TrueContactForces());
  std::vector<ContactRow> contacts;
  if (fs::exists(layout.Results().Contacts(), ec)) {
    contacts = ReadContactsCsv(layout.Results().Contacts());
  }
  for (const std::string& part : true_fingers.parts) {
    BodyTrackComparison c = CompareBody(true_fingers, fingers, part);
    const auto reproj = reprojection.fingertip_mean_px.find(part);
    if (reproj != reprojection.fingertip_mean_px.end()) c.reproj_mean_px = reproj->second;
    for (const ContactRow& row : contacts) {
      if (row.finger != part) continue;
      const auto it = true_contacts.find({row.step, part});
      if (it == true_contacts.end()) continue;
      const double e = (row.point_in_object - it->second).norm() * 1e3;
      c.contact_err_mm_max = std::max(c.contact_err_mm_max.value_or(0.0), e);
    }
    comparison.fingertips[part] = c;
  }
  return comparison;
}

std::string TrackComparison::BriefReport() const {
  if (!has_results) return "Tracking: not compared (the session has not been tracked).";
  double rot = 0.0, trans = 0.0;
  for (const auto& [finger, c] : fingertips) {
    rot = std::max(rot, c.rot_err_deg_max);
    trans = std::max(trans, c.trans_err_mm_max);
  }
  std::string report = fmt::format(
      "Tracking: the object at {} of {} steps, at most {:.3f} deg and {:.3f} mm off",
      object.steps_tracked, object.steps_total, object.rot_err_deg_max,
      object.trans_err_mm_max);
  if (!fingertips.empty()) {
    report +=
        fmt::format("; the fingertips at most {:.3f} deg and {:.3f} mm", rot, trans);
  }
  return report + ".";
}

}  // namespace hoikit
