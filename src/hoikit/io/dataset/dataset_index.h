// The samples of a learning dataset export: DIR/index.jsonl, one JSON object per line,
// one line per (session, rotation step) (docs/dataset.md has the layout and a PyTorch
// Dataset that reads it). Paths are relative to DIR; units SI; poses are 4x4
// homogeneous matrices as nested rows, named target_from_source:
//
//   {"id": "box1/step_007", "session": "box1", "step": 7, "rotation_rad": 2.199,
//    "images": {"left": "box1/capture/step_007/left.png", ...},
//    "rig": "box1/results/rig.yaml", "intrinsics": {"left": "box1/results/...", ...},
//    "poses": "results",
//    "box_from_object": [[r00, r01, r02, tx], [...], [...], [0, 0, 0, 1]],
//    "object_from_finger": {"thumb": [[...]], ...},
//    "contacts": {"thumb": {"point_in_object": [x, y, z], "normal_in_object": [...]}},
//    "forces": {"thumb": {"reading_n": 4.01, "raw": null}, ...},
//    "labels": {"source": "box1/object.yaml", "mass_kg": 0.13222,
//               "com_in_object": [...], "inertia_about_com_in_object": [[3] x 3],
//               "com_in_box": [...], "inertia_about_com_in_box": [[3] x 3]}}
//
// A camera whose image is missing, a finger without a pose or contact, a missing rig
// or intrinsics file is absent from its map (or null), never NaN. Numbers are written
// with the digits that read back to the same double.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/physics/mass_properties.h"

namespace hoikit {

struct DatasetContact {
  Eigen::Vector3d point_in_object = Eigen::Vector3d::Zero();   // metres
  Eigen::Vector3d normal_in_object = Eigen::Vector3d::Zero();  // unit, into the object
};

struct DatasetForce {
  double reading_n = 0.0;     // the sensor's reading, newtons
  std::optional<double> raw;  // the sensor's raw value (ADC counts), when recorded
};

struct DatasetSample {
  std::string session;  // the session's name in the export (a folder under DIR)
  int step = 0;
  double rotation_rad = 0.0;                      // gripper rotation at the step
  std::map<std::string, std::string> images;      // camera -> path under DIR
  std::string rig;                                // path under DIR, or empty
  std::map<std::string, std::string> intrinsics;  // camera -> path under DIR
  std::string poses;                              // "results" or "ground_truth"
  Eigen::Matrix4d box_from_object = Eigen::Matrix4d::Identity();
  std::map<std::string, Eigen::Matrix4d> object_from_finger;
  std::map<std::string, DatasetContact> contacts;
  std::map<std::string, DatasetForce> forces;
  std::string labels_source;  // path under DIR of the file the labels come from
  MassProperties in_object;   // labels in the object frame
  MassProperties in_box;      // the same body in the box frame at this step

  std::string Id() const;  // "<session>/step_NNN"
};

nlohmann::json DatasetSampleJson(const DatasetSample& sample);

// An index line as read back: the whole object, with the keys an extension needs.
struct DatasetIndexLine {
  std::string session;
  int step = 0;
  nlohmann::json value;
};

// Writes the lines atomically, one compact JSON object per line, in the given order.
void WriteDatasetIndex(const std::filesystem::path& path,
                       const std::vector<nlohmann::json>& lines);
// Reads DIR/index.jsonl. Errors (kBadInput) name the file and line: a line that is not
// a JSON object, a missing or mistyped "session" or "step", an id seen twice.
std::vector<DatasetIndexLine> ReadDatasetIndex(const std::filesystem::path& path);

}  // namespace hoikit
