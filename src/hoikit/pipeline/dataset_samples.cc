#include "hoikit/pipeline/dataset_samples.h"

#include <map>
#include <nlohmann/json.hpp>

#include "hoikit/core/error.h"
#include "hoikit/core/input_file.h"
#include "hoikit/io/acquisition/forces_raw_csv.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/physics/mass_properties_yaml.h"
#include "hoikit/io/physics/modular_object_yaml.h"
#include "hoikit/io/session/session.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/physics/modular_object.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

// Collects the files the samples name, as paths under DIR.
class FileList {
 public:
  FileList(fs::path root, std::string name)
      : root_(std::move(root)), name_(std::move(name)) {}

  // The file's path under DIR ("<name>/<path in the session>"); adds it once.
  std::string Add(const fs::path& file) {
    const std::string relative =
        name_ + "/" + file.lexically_relative(root_).generic_string();
    if (added_.emplace(relative, file).second) files_.emplace_back(file, relative);
    return relative;
  }
  // Adds the file when it exists; empty when it does not.
  std::string AddIfExists(const fs::path& file) {
    return fs::is_regular_file(file) ? Add(file) : std::string();
  }
  std::vector<std::pair<fs::path, std::string>> Take() { return std::move(files_); }

 private:
  fs::path root_;
  std::string name_;
  std::map<std::string, fs::path> added_;
  std::vector<std::pair<fs::path, std::string>> files_;
};

std::map<std::pair<int, std::string>, DatasetContact> ReadContacts(
    const SessionLayout& layout, bool truth, FileList* files) {
  std::map<std::pair<int, std::string>, DatasetContact> out;
  if (truth) {
    RequireInputFile(layout.TrueContactForces(),
                "a synthetic session has it; leave out --truth");
    files->Add(layout.TrueContactForces());
    for (const ContactForceRow& r : ReadContactForcesCsv(layout.TrueContactForces())) {
      out[{r.step, r.finger}] = {r.point_in_object, r.normal_in_object};
    }
    return out;
  }
  const fs::path path = layout.Results().Contacts();
  RequireInputFile(path, "run hoikit track first");
  files->Add(path);
  for (const ContactRow& r : ReadContactsCsv(path)) {
    out[{r.step, r.finger}] = {r.point_in_object, r.normal_in_object};
  }
  return out;
}

// The inertial labels: the configuration (as `hoikit mass` computes them) or the
// session's true mass properties.
MassProperties ReadLabels(const SessionLayout& layout, FileList* files,
                          std::string* source) {
  if (fs::exists(layout.ObjectConfig())) {
    *source = files->Add(layout.ObjectConfig());
    files->AddIfExists(layout.GroundTruth().MassProperties());
    return ComputeModularObjectMass(ReadModularObjectYaml(layout.ObjectConfig())).total;
  }
  const fs::path truth = layout.GroundTruth().MassProperties();
  if (!fs::exists(truth)) {
    ThrowBadInput(
        "no inertial labels: neither object.yaml nor "
        "ground_truth/mass_properties.yaml",
        {layout.root.string()},
        "write the object's configuration to SESSION/object.yaml "
        "(docs/physics.md)");
  }
  *source = files->Add(truth);
  return ReadMassPropertiesYaml(truth);
}

// The rig the poses were tracked with: rig.yaml beside them, or else the rig
// results/track_summary.json names (`hoikit track --rig`) when it lies in the session.
fs::path TrackedRig(const SessionLayout& layout, const SessionFiles& poses) {
  if (fs::is_regular_file(poses.Rig())) return poses.Rig();
  const fs::path summary = layout.Results().dir / "track_summary.json";
  if (poses.dir != layout.Results().dir || !fs::is_regular_file(summary)) return {};
  const nlohmann::json j = nlohmann::json::parse(ReadWholeFile(summary), nullptr, false);
  if (!j.is_object() || !j.contains("rig") || !j["rig"].is_string()) return {};
  const fs::path rig = j["rig"].get<std::string>();
  if (!fs::is_regular_file(rig)) return {};
  const fs::path root = fs::weakly_canonical(layout.root);
  const fs::path inside = fs::weakly_canonical(rig).lexically_relative(root);
  if (inside.empty() || *inside.begin() == "..") return {};
  return layout.root / inside;
}

}  // namespace

SessionSamples CollectSessionSamples(const fs::path& session, const std::string& name,
                                     bool use_truth) {
  const SessionLayout layout(session);
  FileList files(session, name);
  RequireInputFile(layout.SessionYaml(), "not a session folder");
  const SessionSpec spec = ReadSessionSpec(layout.SessionYaml());
  files.Add(layout.SessionYaml());
  for (const fs::path& map :
       {layout.BoxMarkers(), layout.ObjectMarkers(), layout.FingertipMarkers()}) {
    files.AddIfExists(map);
  }
  RequireInputFile(layout.Forces(), "");
  files.Add(layout.Forces());
  const ForceReadings readings = ReadForcesCsv(layout.Forces());
  // The sensors' raw counts, when the session was acquired with the box (hoikit acquire).
  const fs::path raw_path = layout.CaptureDir() / "forces_raw.csv";
  RawForceReadings raw;
  if (fs::exists(raw_path)) {
    files.Add(raw_path);
    raw = ReadRawForcesCsv(raw_path);
  }
  std::map<std::pair<int, std::string>, double> raw_count;  // (step, sensor) -> counts
  for (const RawForceStep& step : raw.steps) {
    for (std::size_t i = 0; i < raw.sensors.size(); ++i) {
      raw_count[{step.step, raw.sensors[i]}] = step.raw_counts[i];
    }
  }

  const SessionFiles poses = use_truth ? layout.GroundTruth() : layout.Results();
  RequireInputFile(poses.ObjectPoses(), use_truth ? "" : "run hoikit track first");
  files.Add(poses.ObjectPoses());
  const PoseSequence objects = ReadPosesYaml(poses.ObjectPoses());
  PoseSequence fingers;
  if (fs::exists(poses.FingertipPoses())) {
    files.Add(poses.FingertipPoses());
    fingers = ReadPosesYaml(poses.FingertipPoses());
  }
  const auto contacts = ReadContacts(layout, use_truth, &files);
  const fs::path rig_file = TrackedRig(layout, poses);
  const std::string rig = rig_file.empty() ? std::string() : files.Add(rig_file);
  std::map<std::string, std::string> intrinsics;
  for (const std::string& camera : spec.cameras) {
    const std::string path = files.AddIfExists(poses.Intrinsics(camera));
    if (!path.empty()) intrinsics[camera] = path;
  }
  std::string labels_source;
  const MassProperties labels = ReadLabels(layout, &files, &labels_source);

  std::map<int, std::size_t> force_row;
  for (std::size_t row = 0; row < readings.steps.size(); ++row) {
    force_row[readings.steps[row].step] = row;
  }
  SessionSamples out;
  for (int k = 0; k < spec.num_steps; ++k) {
    const Rigid3d* box_from_object = objects.Find(k);
    if (box_from_object == nullptr) {
      out.steps_without_pose.push_back(k);
      continue;
    }
    DatasetSample s;
    s.session = name;
    s.step = k;
    s.rotation_rad = k * spec.step_rotation_rad;
    for (const std::string& camera : spec.cameras) {
      const std::string image = files.AddIfExists(layout.CaptureImage(k, camera));
      if (image.empty()) {
        ++out.images_missing;
      } else {
        s.images[camera] = image;
      }
    }
    s.rig = rig;
    s.intrinsics = intrinsics;
    s.poses = use_truth ? "ground_truth" : "results";
    s.box_from_object = box_from_object->ToMatrix4();
    for (const std::string& finger : spec.fingertips) {
      if (const Rigid3d* pose = fingers.Find(k, finger)) {
        s.object_from_finger[finger] = pose->ToMatrix4();
      }
      const auto contact = contacts.find({k, finger});
      if (contact != contacts.end()) s.contacts[finger] = contact->second;
    }
    if (const auto row = force_row.find(k); row != force_row.end()) {
      s.rotation_rad = readings.steps[row->second].rotation_rad;
      for (const std::string& finger : readings.fingers) {
        s.forces[finger].reading_n = readings.Force(row->second, finger);
        if (const auto count = raw_count.find({k, finger}); count != raw_count.end()) {
          s.forces[finger].raw = count->second;
        }
      }
    }
    s.labels_source = labels_source;
    s.in_object = labels;
    s.in_box = ExpressIn(*box_from_object, labels);
    out.samples.push_back(std::move(s));
  }
  out.files = files.Take();
  return out;
}

}  // namespace hoikit
