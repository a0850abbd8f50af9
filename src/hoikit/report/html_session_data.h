// What the HTML report (html_report.h) shows of a session, read from its folder with
// the io/ readers and the compare stage (pipeline/compare_stage.h): each part is
// either there or absent with the reason, so a session where only some stages ran
// still gets a page. A file that exists but cannot be read is a problem: the part is
// absent with the reader's message (which names the file), and the message is also
// listed in `problems`, which the page shows and `hoikit report` prints on stderr.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/marker_residuals_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/physics/mass_properties_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/markers/marker_map.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/mass_stage.h"
#include "hoikit/pipeline/range_eval_stage.h"
#include "hoikit/report/html_hands_data.h"
#include "hoikit/report/html_report_part.h"
#include "hoikit/report/html_track_summary.h"

namespace hoikit {

// Image positions of one camera's corners (pixels) and their errors against the
// truth, when the session has both (html_corner_errors.h).
struct CameraCorners {
  std::vector<Eigen::Vector2d> calib_detected;  // every detected chessboard corner
  std::vector<Eigen::Vector2d> calib_error_px;  // detected - true chessboard corner
  std::vector<Eigen::Vector2d> marker_error_px;  // detected - true capture marker corner
};

struct SessionReportData {
  std::filesystem::path root;
  ReportPart<SessionSpec> spec;                         // session.yaml
  std::map<std::string, ReportPart<Intrinsics>> intrinsics;  // results/intrinsics
  ReportPart<RigFile> rig;                              // results/rig.yaml
  // results/marker_residuals.csv (hoikit locate), per camera and box marker.
  ReportPart<std::vector<MarkerResidualsRow>> marker_residuals;
  ReportPart<RigFile> true_rig;                         // ground_truth/rig.yaml
  ReportPart<MarkerMap> box_markers, object_markers, fingertip_markers;  // markers/
  ReportPart<PoseSequence> object_poses, true_object_poses;        // box_from_object
  ReportPart<PoseSequence> fingertip_poses, true_fingertip_poses;  // object_from_finger
  ReportPart<TrackSummaryFigures> track_summary;   // results/track_summary.json
  ReportPart<std::vector<ContactRow>> contacts;    // results/contacts.csv
  ReportPart<std::vector<ContactForceRow>> true_contact_forces;
  ReportPart<ForceReadings> forces;                // capture/forces.csv
  ReportPart<MassStageSummary> mass;               // computed from object.yaml
  ReportPart<ObjectMassProperties> true_mass;      // ground_truth/mass_properties.yaml
  ReportPart<CompareSummary> comparison;           // CompareSession, synthetic only
  std::map<std::string, CameraCorners> corners;    // by camera, session order
  HandsReportData hands;  // a multi-view hands session's parts (html_hands_data.h)
  // A hands-mono session (session.json): `hoikit range eval`'s evaluation of it.
  ReportPart<RangeEvalSummary> ranging;
  std::vector<std::string> problems;  // unreadable files, each message naming its file
  // A problem was the system's (permission denied, a read error: Error kIo or a
  // filesystem_error), not the data's.
  bool io_problem = false;

  // The session's cameras (session.yaml, else the rig's), in order.
  std::vector<std::string> Cameras() const;
};

// Reads everything the page shows. Throws Error(kBadInput) only when `session` is not
// a folder; every other failure is an absent part (and a problem when a file exists
// but cannot be read).
SessionReportData LoadSessionReportData(const std::filesystem::path& session);

}  // namespace hoikit
