#include "hoikit/io/tracking/track_summary_json.h"

#include <fstream>
#include <numbers>

#include "hoikit/core/angles.h"
#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/json_value.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {


std::vector<double> RowMajor(const Eigen::Matrix4d& m) {
  std::vector<double> v;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) v.push_back(m(r, c));
  }
  return v;
}

nlohmann::json PoseJson(const BodyPoseResult& r) {
  nlohmann::json j;
  j["ok"] = r.ok;
  if (!r.ok) {
    j["failure"] = r.failure;
    return j;
  }
  j["num_cameras"] = r.num_cameras;
  j["single_view"] = r.single_view();
  j["num_markers"] = r.num_markers;
  j["num_outliers"] = r.num_outliers;
  j["num_corner_outliers"] = r.num_corner_outliers;
  j["num_oblique_markers"] = r.num_oblique;
  j["reproj_rms_px"] = r.rms_px;
  j["reproj_mean_px"] = r.mean_px;
  if (r.has_covariance()) {
    j["rot_sigma_deg"] = r.rot_sigma_deg();
    j["trans_sigma_mm"] = r.trans_sigma_mm();
  }
  return j;
}

// Steps tracked, single-view and without a pose, over `results` (one per step).
nlohmann::json BodyStepsJson(const std::vector<const StepTrack*>& steps,
                             const std::vector<const BodyPoseResult*>& results) {
  nlohmann::json single = nlohmann::json::array(), none = nlohmann::json::array();
  int tracked = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i]->ok) {
      none.push_back(steps[i]->step);
      continue;
    }
    ++tracked;
    if (results[i]->single_view()) single.push_back(steps[i]->step);
  }
  return {{"steps_tracked", tracked},
          {"single_view_steps", single},
          {"steps_without_pose", none}};
}

nlohmann::json BodyErrorTableJson(const BodyErrorTable& table) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ErrorTableRow& row : table.rows) {
    rows.push_back({{"camera", row.camera},
                    {"mean_px", row.stats.mean_px},
                    {"std_px", row.stats.std_px},
                    {"median_px", row.stats.median_px},
                    {"rms_px", row.stats.rms_px},
                    {"max_px", row.stats.max_px},
                    {"num_markers", row.num_markers},
                    {"num_corners", row.stats.count}});
  }
  const ErrorDirection& d = table.direction;
  nlohmann::json direction = {{"count", d.count},
                              {"bias_px", {d.mean_px.x(), d.mean_px.y()}},
                              {"covariance_px2",
                               {{d.covariance_px2(0, 0), d.covariance_px2(0, 1)},
                                {d.covariance_px2(1, 0), d.covariance_px2(1, 1)}}},
                              {"ellipse_1sigma",
                               {{"major_px", d.sigma_major_px},
                                {"minor_px", d.sigma_minor_px},
                                {"major_angle_deg", d.major_angle_rad * kDegreesPerRadian}}}};
  return {{"body", table.body}, {"rows", rows}, {"error_direction", direction}};
}

nlohmann::json RigidGraspJson(const RigidGraspResult& g) {
  nlohmann::json gj = {{"rigid", g.rigid}, {"ok", g.joint.ok}};
  if (g.joint.ok) {
    gj["steps_used"] = g.steps_used;
    gj["steps_compared"] = g.steps.size();
    gj["reproj_rms_px"] = g.joint.rms_px;
    gj["rot_dev_deg_max"] = g.rot_dev_deg_max;
    gj["rot_dev_deg_rms"] = g.rot_dev_deg_rms;
    gj["trans_dev_mm_max"] = g.trans_dev_mm_max;
    gj["trans_dev_mm_rms"] = g.trans_dev_mm_rms;
    gj["object_from_finger"] = RowMajor(g.joint.ref_from_body.ToMatrix4());
  } else {
    gj["failure"] = g.joint.failure;
  }
  return gj;
}

}  // namespace

nlohmann::json TrackSummaryJson(const TrackRunRecord& record) {
  const TrackResult& result = record.result;
  nlohmann::json j;
  j["rig"] = record.rig.string();
  j["cameras"] = record.cameras;
  j["fingers"] = record.fingers;
  j["steps_total"] = record.steps_total;
  j["cameras_not_in_rig"] = record.not_in_rig;
  j["missing_images"] = record.missing_images;
  j["detections"] = record.detections;

  std::vector<const StepTrack*> steps;
  std::vector<const BodyPoseResult*> object;
  for (const StepTrack& s : result.steps) {
    steps.push_back(&s);
    object.push_back(&s.object);
  }
  j["object"] = BodyStepsJson(steps, object);
  if (!record.tables.empty()) {
    j["object"]["reproj_mean_px"] = record.tables[0].overall().stats.mean_px;
    j["object"]["reproj_rms_px"] = record.tables[0].overall().stats.rms_px;
  }
  j["fingertips"] = nlohmann::json::object();
  for (std::size_t f = 0; f < record.fingers.size(); ++f) {
    std::vector<const BodyPoseResult*> finger;
    for (const StepTrack& s : result.steps) finger.push_back(&s.fingers[f]);
    nlohmann::json fj = BodyStepsJson(steps, finger);
    if (f + 1 < record.tables.size()) {
      fj["reproj_mean_px"] = record.tables[f + 1].overall().stats.mean_px;
      fj["reproj_rms_px"] = record.tables[f + 1].overall().stats.rms_px;
    }
    if (f < result.grasp.size()) fj["rigid_grasp"] = RigidGraspJson(result.grasp[f]);
    j["fingertips"][record.fingers[f]] = fj;
  }
  j["tables"] = nlohmann::json::array();
  for (const BodyErrorTable& t : record.tables)
    j["tables"].push_back(BodyErrorTableJson(t));
  j["steps"] = nlohmann::json::array();
  for (const StepTrack& s : result.steps) {
    nlohmann::json sj = {{"step", s.step},
                         {"missing_cameras", s.missing_cameras},
                         {"unmatched_detections", s.unmatched_detections},
                         {"reidentified_detections", s.reidentified},
                         {"object", PoseJson(s.object)}};
    for (std::size_t f = 0; f < record.fingers.size(); ++f) {
      sj["fingers"][record.fingers[f]] = PoseJson(s.fingers[f]);
    }
    j["steps"].push_back(sj);
  }
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& p : record.outputs) outputs.push_back(p.string());
  j["outputs"] = outputs;
  j["timing_s"] = {{"detect", record.detect_s},
                   {"solve", record.solve_s},
                   {"write", record.write_s},
                   {"total", record.seconds}};
  return j;
}

void WriteTrackSummaryJson(const fs::path& path, const TrackRunRecord& record) {
  WriteFileAtomic(path, TrackSummaryJson(record).dump(2) + "\n");
}

TrackSummaryReprojection ReadTrackSummaryReprojection(const fs::path& path) {
  TrackSummaryReprojection reprojection;
  std::error_code ec;
  if (!fs::exists(path, ec)) return reprojection;
  nlohmann::json summary;
  try {
    std::ifstream in(path);
    summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    ThrowBadInput(std::string("malformed JSON: ") + e.what(), {path.string()});
  }
  if (summary.contains("object") && summary["object"].contains("reproj_mean_px")) {
    reprojection.object_mean_px = JsonDouble(summary["object"]["reproj_mean_px"],
                                             {path.string(), 0, "object.reproj_mean_px"});
  }
  if (summary.contains("fingertips") && summary["fingertips"].is_object()) {
    for (const auto& [finger, body] : summary["fingertips"].items()) {
      if (body.contains("reproj_mean_px")) {
        reprojection.fingertip_mean_px[finger] = JsonDouble(
            body["reproj_mean_px"],
            {path.string(), 0, "fingertips." + finger + ".reproj_mean_px"});
      }
    }
  }
  return reprojection;
}

}  // namespace hoikit
