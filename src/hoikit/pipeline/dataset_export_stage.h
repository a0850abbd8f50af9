// The dataset export stage (`hoikit dataset export SESSION... --out DIR`): one learning
// sample per session and rotation step (seed 004 §2.1) -- the capture images per
// camera, the rig, box_from_object, each object_from_finger, the contact points and
// normals, the force readings, and the ground-truth mass, centre of mass and inertia in
// the object frame and in the box frame at that step -- in the layout of
// docs/dataset.md: DIR/index.jsonl (io/dataset/dataset_index.h), DIR/manifest.json
// (io/dataset/dataset_manifest.h) and a copy of each session's files under
// DIR/<session name>/ at their session paths.
//
// Per session it reads session.yaml, capture/forces.csv, the poses and contacts of
// results/ (written by `hoikit track`; with use_truth those of ground_truth/), the rig
// and intrinsics beside them when present (else the rig that track_summary.json
// names, when it lies in the session), and the labels from object.yaml (computed by
// physics/modular_object.h, as `hoikit mass` does) or else
// ground_truth/mass_properties.yaml. A step without an object pose gives no sample
// and is listed.
//
// Into a DIR that holds an export already, the stage first checks every file against
// the manifest (a changed or missing file is bad input: the export is not what its
// manifest says), then adds the sessions given: a session already in the export is
// exported again (its samples replaced, only the files whose digest changed copied),
// the others are kept as they are.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct DatasetExportOptions {
  std::filesystem::path out;  // the export folder (created; empty or an export)
  bool use_truth = false;     // ground-truth poses and contacts instead of results/

  void Check() const;
};

struct DatasetSessionExport {
  std::string name;  // its folder under DIR (the session folder's name)
  std::filesystem::path source;
  std::string status;  // "new", "updated" or "unchanged"
  int samples = 0;
  std::vector<int> steps_without_pose;
  int images_missing = 0;  // (step, camera) without a capture image
};

struct DatasetExportSummary {
  std::filesystem::path out;
  std::vector<DatasetSessionExport> sessions;  // the ones given, in order
  int sessions_total = 0;                      // in the export afterwards
  int samples_total = 0;
  int files_copied = 0, files_kept = 0;
  double bytes_copied = 0.0;
  double seconds = 0.0;

  // "Exported 20 samples of 1 session to DIR (1 new): 84 files copied (12.3 MB), 0
  // kept; the export holds 20 samples of 1 session."
  std::string BriefReport() const;
};

// Errors: kBadInput for a missing or malformed session file, two sessions of one name,
// an `out` that is neither empty nor an export, an export whose files differ from its
// manifest; kIo when a file cannot be written.
DatasetExportSummary ExportDataset(const std::vector<std::filesystem::path>& sessions,
                                   const DatasetExportOptions& options);

struct DatasetCheckSummary {
  std::filesystem::path dir;
  int files = 0, samples = 0, sessions = 0;
  std::vector<std::string> problems;  // "box1/x.png: sha256 differs", "... missing"
  double seconds = 0.0;
};

// `hoikit dataset check DIR`: every file of the manifest present with its digest, and
// the index readable with the manifest's sample count.
DatasetCheckSummary CheckDataset(const std::filesystem::path& dir);

}  // namespace hoikit
