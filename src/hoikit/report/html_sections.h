// The sections of the HTML report (html_report.h), one file each: every function
// returns its <section> (html_text.h HtmlSection), or the section marked absent with
// the reason when the session lacks what it shows. Numbers are written with
// HtmlNumber, so the page's figures are the summaries' values as printed.
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/report/html_session_data.h"

namespace hoikit {

// What the session is, what the page holds and lacks, and the files it could not read.
std::string OverviewSection(const SessionReportData& data);
// Seed 004 Table 6.1 per camera (with the intrinsics' errors against the truth), the
// corners' coverage of each image, the per-view residuals (histogram and box plots),
// the projection's 1-sigma over each image (from the intrinsics' covariance) and the
// detected corners' errors against the true ones.
std::string CalibrationSection(const SessionReportData& data);
// Seed 004 Table 6.2 per camera with the pose's error against the truth, the residuals
// per box marker (table, box plot by camera, bars per camera), and the marker corners'
// detection errors.
std::string CameraPosesSection(const SessionReportData& data);
// Seed 004 Tables 6.3-6.5, per-step pose errors with 1 sigma against the truth, the
// error-direction scatter with 1-sigma ellipses (Figs. 6.5/6.7), the rigid-grasp
// deviations and contacts.
std::string TrackingSection(const SessionReportData& data);
// Force readings per step (beside the true normal forces) and the mass properties.
std::string PhysicsSection(const SessionReportData& data);
// Multi-view hands (html_hands_data.h): MPJPE per keypoint against the truth, each
// camera's detections kept by RANSAC, the hand fit's MPJPE / MPVPE.
std::string HandsSection(const SessionReportData& data);
// A hands-mono session's `hoikit range eval`: seed 000 Tables 2-4 per model, the MRE
// per model and condition with the limit, and MRE against the true distance.
std::string RangingSection(const SessionReportData& data);

// The 3D scene's data (web/report/scene.js reads it): box-frame metres.
//   {"cameras": [{"name", "box_from_cam": 16 row-major, "fx", "fy", "cx", "cy",
//                 "width", "height", "truth": bool}],
//    "box_panels": [[12 numbers: 4 corners]], "steps": [0, 1, ...],
//    "bodies": [{"name", "panels": [[12]] (body frame),
//                "poses": {"STEP": 16 row-major box_from_body}, "true_poses": {...}}],
//    "contacts": {"STEP": [{"finger", "point": [3], "force": [3] N}]},
//    "hands": HandsSceneJson}
// A multi-view hands session has its rig's cameras (frame "table" for "box") and its
// hand frames as the steps.
nlohmann::json SceneJson(const SessionReportData& data);
// The hands' part of the scene, rig frame, metres (0.1 mm):
//   {"bones": [[parent, child] x 20], "frames": {"FRAME": [{"side", "points": [[3] or
//    null x 21]}]} (hands with at least one bone's two ends), "true_frames": {same,
//    the truth}, "mesh_faces": {"left": [3F ids]},
//    "meshes": {"FRAME": [{"side", "vertices": [3V]}]}}
nlohmann::json HandsSceneJson(const HandsReportData& hands);
// The frames the hands have a bone or a mesh in, ascending.
std::vector<std::int64_t> HandsSceneFrames(const HandsReportData& hands);
// The 3D view's canvas, its controls, and SceneJson inlined.
std::string SceneSection(const SessionReportData& data);

}  // namespace hoikit
