#include "hoikit/pipeline/simulate_box_files.h"

#include <numbers>

#include "hoikit/core/atomic_file.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/tracking/pose_yaml.h"
#include "hoikit/io/calibration/rig_yaml.h"

namespace hoikit {
namespace {

void WriteForces(const SessionLayout& layout, const BoxWorld& world) {
  CsvWriter csv({"step", "rotation_rad", "thumb_n", "index_n", "middle_n", "pinky_n"});
  csv.AddComment(
      "Fingertip force sensor readings per rotation step (FSR, newtons, range 0-10 N).");
  csv.AddComment("rotation_rad: gripper rotation about its pronation axis (box y axis).");
  for (std::size_t k = 0; k < world.forces.size(); ++k) {
    std::vector<std::string> row = {std::to_string(k),
                                    FormatDouble(world.rotation_rad[k])};
    for (const double r : world.forces[k].reading_n) row.push_back(FormatDouble(r));
    csv.AddRow(row);
  }
  WriteFileAtomic(layout.Forces(), csv.str());
}

void WriteContactForces(const SessionLayout& layout, const BoxWorld& world) {
  CsvWriter csv({"step", "finger", "px", "py", "pz", "nx", "ny", "nz", "fx", "fy", "fz",
                 "normal_n"});
  csv.AddComment(
      "True contact forces on the object (object frame): point p (m), inward normal n,");
  csv.AddComment(
      "force f (N, normal push plus friction). Static equilibrium: sum f = -m g and");
  csv.AddComment("sum (p - com) x f = 0 (src/hoikit/sim/grasp_forces.h).");
  for (std::size_t k = 0; k < world.forces.size(); ++k) {
    for (std::size_t f = 0; f < world.contacts[k].size(); ++f) {
      const Contact& c = world.contacts[k][f];
      const Eigen::Vector3d& force = world.forces[k].force_in_object[f];
      csv.AddRow(
          {std::to_string(k), c.finger, FormatDouble(c.point_in_object.x()),
           FormatDouble(c.point_in_object.y()), FormatDouble(c.point_in_object.z()),
           FormatDouble(c.normal_in_object.x()), FormatDouble(c.normal_in_object.y()),
           FormatDouble(c.normal_in_object.z()), FormatDouble(force.x()),
           FormatDouble(force.y()), FormatDouble(force.z()),
           FormatDouble(world.forces[k].normal_n[f])});
    }
  }
  WriteFileAtomic(layout.GroundTruth().dir / "contact_forces.csv", csv.str());
}

void WriteMassProperties(const SessionLayout& layout, const BoxWorld& world) {
  const ModularObject& object = world.object;
  YamlWriter w(layout.GroundTruth().MassProperties());
  w.Comment(
      " True mass properties of the modular test object (seed 004 §4.2), SI units,");
  w.Comment(" object frame (origin at the geometric centre, axes along the edges).");
  w.Double("mass_kg", object.mass.mass_kg);
  w.Matrix("com_in_object", object.mass.com_in_object);
  w.Matrix("inertia_about_com", object.mass.inertia_about_com);
  w.Matrix("object_dims_m", object.options.dims);
  w.Double("shell_mass_kg", object.options.shell_mass_kg);
  w.Double("bar_mass_kg", object.options.bar_density * object.options.bar_dims.prod());
  w.Matrix("bar_dims_m", object.options.bar_dims);
  cv::FileStorage& fs = w.fs();
  fs << "cavity_grid"
     << "[" << object.options.cavities_x << object.options.cavities_y << "]";
  fs << "filled_cavities"
     << "[";
  for (const int c : object.filled) fs << c;
  fs << "]";
  Eigen::MatrixXd centres(object.filled.size(), 3);
  for (std::size_t i = 0; i < object.filled.size(); ++i) {
    centres.row(i) = object.CavityCentre(object.filled[i]).transpose();
  }
  if (!object.filled.empty()) w.Matrix("filled_cavity_centres_m", centres);
  w.Double("gravity_m_s2", world.options.forces.gravity);
  w.Commit();
}

}  // namespace

void WriteSessionFiles(const SessionLayout& layout, const BoxWorld& world,
                       const CalibViewsOptions& calib, const std::string& source) {
  SessionSpec spec;
  spec.description =
      "Synthetic acquisition box (seed 004 §4): four wide-angle cameras, marker panels, "
      "the modular object held by the hand-shaped gripper rotating about its pronation "
      "axis; greyscale 8-bit PNG images.";
  spec.source = source;
  spec.synthetic = true;
  spec.cameras = world.rig.Names();
  spec.image_width = world.options.lens.width;
  spec.image_height = world.options.lens.height;
  spec.aruco_dictionary = world.options.dictionary;
  spec.marker_side_m = world.options.panel_marker_side_m;
  spec.board = calib.board;
  spec.calib_views = calib.views;
  spec.num_steps = world.options.steps;
  spec.step_rotation_rad = 2 * std::numbers::pi / world.options.steps;
  spec.fingertips.assign(kFingerNames.begin(), kFingerNames.end());
  WriteSessionSpec(layout.SessionYaml(), spec);

  WriteMarkerMapCsv(layout.BoxMarkers(), world.box_markers);
  WriteMarkerMapCsv(layout.ObjectMarkers(), world.object_markers);
  WriteMarkerMapCsv(layout.FingertipMarkers(), world.fingertip_markers);
  WriteForces(layout, world);

  const SessionFiles truth = layout.GroundTruth();
  for (const RigCamera& cam : world.rig.cameras) {
    WriteIntrinsicsYaml(truth.Intrinsics(cam.name), cam.camera);
  }
  WriteRigYaml(truth.Rig(), world.rig);
  PoseSequence objects;
  objects.transform = "box_from_object";
  objects.num_steps = world.options.steps;
  PoseSequence fingers;
  fingers.transform = "object_from_finger";
  fingers.num_steps = world.options.steps;
  fingers.parts.assign(kFingerNames.begin(), kFingerNames.end());
  for (int k = 0; k < world.options.steps; ++k) {
    objects.Set(k, world.box_from_object[k]);
    for (int f = 0; f < 4; ++f)
      fingers.Set(k, kFingerNames[f], world.object_from_finger[k][f]);
  }
  WritePosesYaml(truth.ObjectPoses(), objects);
  WritePosesYaml(truth.FingertipPoses(), fingers);
  WriteMassProperties(layout, world);
  WriteContactForces(layout, world);
}

void WriteBoardPoses(const SessionLayout& layout, const std::string& camera,
                     const std::vector<Rigid3d>& cam_from_board) {
  PoseSequence poses;
  poses.transform = "cam_from_board";
  poses.num_steps = static_cast<int>(cam_from_board.size());
  for (std::size_t v = 0; v < cam_from_board.size(); ++v) {
    poses.Set(static_cast<int>(v), cam_from_board[v]);
  }
  WritePosesYaml(layout.root / "ground_truth" / "calib" / camera / "board_poses.yaml",
                 poses);
}

}  // namespace hoikit
