#include "hoikit/report/html_session_data.h"

#include <algorithm>
#include <exception>
#include <system_error>

#include "hoikit/core/error.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/report/html_corner_errors.h"

namespace hoikit {
namespace fs = std::filesystem;
namespace {

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// Collects the parts' failures; a message is listed once (the compare stage reads
// files that have their own parts too).
class Problems {
 public:
  Problems(std::vector<std::string>* list, bool* io) : list_(list), io_(io) {}
  template <class Fn>
  std::string Catch(const fs::path& path, Fn&& fn) {
    try {
      fn();
      return {};
    } catch (const Error& e) {
      *io_ = *io_ || e.kind() == ErrorKind::kIo;
      return Add(FormatError(e), e.message());
    } catch (const fs::filesystem_error& e) {
      *io_ = true;
      return Add(e.what(), e.what());
    } catch (const std::exception& e) {  // a library's own (OpenCV's parser)
      return Add(path.string() + ": " + e.what(), e.what());
    }
  }

 private:
  std::string Add(const std::string& message, const std::string& what) {
    const bool seen = std::any_of(list_->begin(), list_->end(), [&](const std::string& m) {
      return m.find(what) != std::string::npos;
    });
    if (!seen) list_->push_back(message);
    return message;
  }
  std::vector<std::string>* list_;
  bool* io_;
};

// The part read from `path` by `read`; absent with `hint` when the file is missing.
template <class T, class Read>
ReportPart<T> Load(const fs::path& path, const std::string& hint, Problems& problems,
                   Read&& read) {
  ReportPart<T> part;
  if (!IsFile(path)) {
    part.absent = path.string() + " not found" + (hint.empty() ? "" : " (" + hint + ")");
    return part;
  }
  part.absent = problems.Catch(path, [&] { part.value = read(path); });
  return part;
}

}  // namespace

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
  Problems problems(&d.problems, &d.io_problem);
  d.spec = Load<SessionSpec>(layout.SessionYaml(), "not a hoikit session", problems,
                             ReadSessionSpec);
  d.rig = Load<RigFile>(results.Rig(), "run `hoikit locate`", problems, ReadRigYaml);
  d.true_rig = Load<RigFile>(truth.Rig(), "synthetic sessions only", problems, ReadRigYaml);
  for (const std::string& camera : d.Cameras()) {
    d.intrinsics[camera] = Load<Intrinsics>(results.Intrinsics(camera),
                                            "run `hoikit calibrate`", problems,
                                            ReadIntrinsicsYaml);
    problems.Catch(session, [&] { d.corners[camera] = ReadCameraCorners(layout, camera); });
  }
  d.box_markers = Load<MarkerMap>(layout.BoxMarkers(), "", problems, ReadMarkerMapCsv);
  d.object_markers = Load<MarkerMap>(layout.ObjectMarkers(), "", problems, ReadMarkerMapCsv);
  d.fingertip_markers =
      Load<MarkerMap>(layout.FingertipMarkers(), "", problems, ReadMarkerMapCsv);
  const std::string track_hint = "run `hoikit track`";
  d.object_poses = Load<PoseSequence>(results.ObjectPoses(), track_hint, problems,
                                      ReadPosesYaml);
  d.true_object_poses = Load<PoseSequence>(truth.ObjectPoses(), "synthetic sessions only",
                                           problems, ReadPosesYaml);
  d.fingertip_poses = Load<PoseSequence>(results.FingertipPoses(), track_hint, problems,
                                         ReadPosesYaml);
  d.true_fingertip_poses = Load<PoseSequence>(
      truth.FingertipPoses(), "synthetic sessions only", problems, ReadPosesYaml);
  d.track_summary = Load<TrackSummaryFigures>(
      results.dir / "track_summary.json", track_hint, problems, ReadTrackSummaryFigures);
  d.contacts = Load<std::vector<ContactRow>>(results.Contacts(), track_hint, problems,
                                             ReadContactsCsv);
  d.true_contact_forces = Load<std::vector<ContactForceRow>>(
      layout.TrueContactForces(), "synthetic sessions only", problems,
      ReadContactForcesCsv);
  d.forces = Load<ForceReadings>(layout.Forces(), "the session has no force readings",
                                 problems, ReadForcesCsv);
  d.mass = Load<MassStageSummary>(layout.ObjectConfig(), "the session has no object "
                                  "configuration", problems, [&](const fs::path&) {
                                    return ComputeObjectMass(session);
                                  });
  d.true_mass = Load<ObjectMassProperties>(truth.MassProperties(), "synthetic sessions only",
                                           problems, ReadMassPropertiesYaml);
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
