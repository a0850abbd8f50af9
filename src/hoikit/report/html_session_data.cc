#include "hoikit/report/html_session_data.h"

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/report/html_corner_errors.h"
#include "hoikit/report/html_part_loader.h"

namespace hoikit {
namespace fs = std::filesystem;

std::vector<std::string> SessionReportData::Cameras() const {
  if (spec) return spec->cameras;
  if (rig) return rig->rig.Names();
  if (true_rig) return true_rig->rig.Names();
  return {};
}

SessionReportData LoadSessionReportData(const fs::path& session) {
  std::error_code ec;
  if (!fs::is_directory(session, ec)) {
    ThrowBadInput("not a session folder", {session.string()},
                  "give the folder `hoikit simulate box` or `hoikit acquire` wrote");
  }
  const SessionLayout layout(session);
  const SessionFiles results = layout.Results(), truth = layout.GroundTruth();
  SessionReportData d;
  d.root = session;
  ReportProblems problems(&d.problems, &d.io_problem);
  d.spec = LoadReportPart<SessionSpec>(layout.SessionYaml(), "not a hoikit session",
                                       problems, ReadSessionSpec);
  d.rig = LoadReportPart<RigFile>(results.Rig(), "run `hoikit locate`", problems,
                                  ReadRigYaml);
  d.marker_residuals = LoadReportPart<std::vector<MarkerResidualsRow>>(
      MarkerResidualsCsvPath(results.dir),
      "run `hoikit locate`; sessions located before it was written have none", problems,
      ReadMarkerResidualsCsv);
  d.true_rig = LoadReportPart<RigFile>(truth.Rig(), "synthetic sessions only", problems,
                                       ReadRigYaml);
  for (const std::string& camera : d.Cameras()) {
    d.intrinsics[camera] =
        LoadReportPart<Intrinsics>(results.Intrinsics(camera), "run `hoikit calibrate`",
                                   problems, ReadIntrinsicsYaml);
    problems.Catch(session,
                   [&] { d.corners[camera] = ReadCameraCorners(layout, camera); });
  }
  d.box_markers =
      LoadReportPart<MarkerMap>(layout.BoxMarkers(), "", problems, ReadMarkerMapCsv);
  d.object_markers =
      LoadReportPart<MarkerMap>(layout.ObjectMarkers(), "", problems, ReadMarkerMapCsv);
  d.fingertip_markers = LoadReportPart<MarkerMap>(layout.FingertipMarkers(), "", problems,
                                                  ReadMarkerMapCsv);
  const std::string track_hint = "run `hoikit track`";
  d.object_poses = LoadReportPart<PoseSequence>(results.ObjectPoses(), track_hint,
                                                problems, ReadPosesYaml);
  d.true_object_poses = LoadReportPart<PoseSequence>(
      truth.ObjectPoses(), "synthetic sessions only", problems, ReadPosesYaml);
  d.fingertip_poses = LoadReportPart<PoseSequence>(results.FingertipPoses(), track_hint,
                                                   problems, ReadPosesYaml);
  d.true_fingertip_poses = LoadReportPart<PoseSequence>(
      truth.FingertipPoses(), "synthetic sessions only", problems, ReadPosesYaml);
  d.track_summary = LoadReportPart<TrackSummaryFigures>(
      results.dir / "track_summary.json", track_hint, problems, ReadTrackSummaryFigures);
  d.contacts = LoadReportPart<std::vector<ContactRow>>(results.Contacts(), track_hint,
                                                       problems, ReadContactsCsv);
  d.true_contact_forces = LoadReportPart<std::vector<ContactForceRow>>(
      layout.TrueContactForces(), "synthetic sessions only", problems,
      ReadContactForcesCsv);
  d.forces = LoadReportPart<ForceReadings>(
      layout.Forces(), "the session has no force readings", problems, ReadForcesCsv);
  d.mass = LoadReportPart<MassStageSummary>(
      layout.ObjectConfig(),
      "the session has no object "
      "configuration",
      problems, [&](const fs::path&) { return ComputeObjectMass(session); });
  d.true_mass = LoadReportPart<ObjectMassProperties>(truth.MassProperties(),
                                                     "synthetic sessions only", problems,
                                                     ReadMassPropertiesYaml);
  d.hands = LoadHandsReportData(session, problems);
  d.ranging = LoadReportPart<RangeEvalSummary>(
      session / "session.json", "written by `hoikit simulate hands-mono`", problems,
      [&](const fs::path&) { return EvaluateRangingSession(session); });
  // The comparison reads files that have their own parts above: its failure makes it
  // absent, and a file it could not read is a problem there already.
  if (!d.true_rig || !d.spec) {
    d.comparison.absent = d.true_rig ? d.spec.absent : d.true_rig.absent;
  } else {
    try {
      d.comparison.value = CompareSession(session);
    } catch (const std::exception& e) {
      d.comparison.absent = e.what();
    }
  }
  return d;
}

}  // namespace hoikit
