// Pose sequences as OpenCV FileStorage YAML (seed 004 §5.2.2-5.2.3: "a homogeneous
// affine transformation matrix per rotation step, stored in a YAML file"):
//
//   %YAML:1.0
//   ---
//   transform: box_from_object     # target_from_source of every matrix
//   units: metres
//   num_steps: 20
//   step_000: !!opencv-matrix      # single body: one 4x4 per step
//     rows: 4
//     cols: 4
//     dt: d
//     data: [ ... row-major ... ]
//
// and for a multi-part body (the fingertips, object_from_finger):
//
//   parts: [ thumb, index, middle, pinky ]
//   step_000:
//     thumb: !!opencv-matrix
//     index: !!opencv-matrix
//
// A step (or a part at a step) without a pose is absent: the file never holds NaN.
// Optionally, how each pose was obtained sits in a `quality` map with the same nesting
// (quality.step_000 or quality.step_000.thumb: num_cameras, num_markers,
// reproj_rms_px). See docs/formats.md.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hoikit/geometry/rigid3.h"

namespace hoikit {

// How one pose was estimated; a tracker flags single-view poses with num_cameras = 1.
struct PoseQuality {
  int num_cameras = 0;         // cameras whose observations were used
  int num_markers = 0;         // marker observations used, over all cameras
  double reproj_rms_px = 0.0;  // RMS reprojection error of their corners, pixels
  // 1-sigma uncertainty of the pose from its observations' noise model: of the
  // rotation error angle (degrees) and of the origin's displacement (millimetres);
  // negative when unknown (not written).
  double rot_sigma_deg = -1.0;
  double trans_sigma_mm = -1.0;
};

struct PoseSequence {
  std::string transform = "box_from_object";  // target_from_source of every pose
  int num_steps = 0;                          // steps in the sequence, 0 .. num_steps-1
  std::vector<std::string> parts;             // empty for a single body
  // (step, part) -> pose; part is "" for a single body.
  std::map<std::pair<int, std::string>, Rigid3d> poses;

  void Set(int step, const Rigid3d& pose) { poses[{step, ""}] = pose; }
  void Set(int step, const std::string& part, const Rigid3d& pose) {
    poses[{step, part}] = pose;
  }
  // The pose, or nullptr when the step (part) has none.
  const Rigid3d* Find(int step, const std::string& part = "") const;

  // Optional, same keys as `poses` (a key here needs a pose).
  std::map<std::pair<int, std::string>, PoseQuality> quality;
  const PoseQuality* FindQuality(int step, const std::string& part = "") const;
};

// Key of a step, "step_007" (three digits at least).
std::string StepKey(int step);

// Writes atomically. A non-finite pose, a step outside [0, num_steps), a part not in
// `parts` (or a part for a single body) is Error(kInternal): the caller has a bug, and
// the file must never hold NaN.
void WritePosesYaml(const std::filesystem::path& path, const PoseSequence& poses);

// Reads and validates (4x4, last row 0 0 0 1, orthonormal rotation to 1e-6, finite).
// Errors name the file and the key ("step_003.thumb").
PoseSequence ReadPosesYaml(const std::filesystem::path& path);

}  // namespace hoikit
