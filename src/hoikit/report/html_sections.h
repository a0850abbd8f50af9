// The sections of the HTML report (html_report.h), one file each: every function
// returns its <section> (html_text.h HtmlSection), or the section marked absent with
// the reason when the session lacks what it shows. Numbers are written with
// HtmlNumber, so the page's figures are the summaries' values as printed.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/report/html_session_data.h"

namespace hoikit {

// What the session is, what the page holds and lacks, and the files it could not read.
std::string OverviewSection(const SessionReportData& data);
// Seed 004 Table 6.1 per camera (with the intrinsics' errors against the truth), the
// corners' coverage of each image, the per-view residuals (histogram and box plots)
// and the detected corners' errors against the true ones.
std::string CalibrationSection(const SessionReportData& data);
// Seed 004 Table 6.2 per camera with the pose's error against the truth, and the
// marker corners' detection errors.
std::string CameraPosesSection(const SessionReportData& data);
// Seed 004 Tables 6.3-6.5, per-step pose errors with 1 sigma against the truth, the
// error-direction scatter with 1-sigma ellipses (Figs. 6.5/6.7), the rigid-grasp
// deviations and contacts.
std::string TrackingSection(const SessionReportData& data);
// Force readings per step (beside the true normal forces) and the mass properties.
std::string PhysicsSection(const SessionReportData& data);
// Multi-view hands and monocular ranging: sessions of the acquisition box hold
// neither, so these say which files they would show.
std::string HandsSection(const SessionReportData& data);
std::string RangingSection(const SessionReportData& data);

// The 3D scene's data (web/report/scene.js reads it): box-frame metres.
//   {"cameras": [{"name", "box_from_cam": 16 row-major, "fx", "fy", "cx", "cy",
//                 "width", "height", "truth": bool}],
//    "box_panels": [[12 numbers: 4 corners]], "steps": [0, 1, ...],
//    "bodies": [{"name", "panels": [[12]] (body frame),
//                "poses": {"STEP": 16 row-major box_from_body}, "true_poses": {...}}],
//    "contacts": {"STEP": [{"finger", "point": [3], "force": [3] N}]}}
nlohmann::json SceneJson(const SessionReportData& data);
// The 3D view's canvas, its controls, and SceneJson inlined.
std::string SceneSection(const SessionReportData& data);

}  // namespace hoikit
