#include "hoikit/pipeline/simulate_box_files.h"

#include <numbers>

#include "hoikit/io/calibration/intrinsics_yaml.h"
#include "hoikit/io/calibration/marker_map_csv.h"
#include "hoikit/io/calibration/rig_yaml.h"
#include "hoikit/io/physics/contact_forces_csv.h"
#include "hoikit/io/physics/forces_csv.h"
#include "hoikit/io/physics/mass_properties_truth_yaml.h"
#include "hoikit/io/physics/modular_object_yaml.h"
#include "hoikit/io/tracking/pose_yaml.h"

namespace hoikit {
namespace {

ForceReadings ToForceReadings(const BoxWorld& world) {
  ForceReadings readings;
  readings.fingers.assign(kFingerNames.begin(), kFingerNames.end());
  for (std::size_t k = 0; k < world.forces.size(); ++k) {
    readings.steps.push_back(
        {static_cast<int>(k), world.rotation_rad[k], world.forces[k].reading_n});
  }
  return readings;
}

std::vector<ContactForceRow> ToContactForceRows(const BoxWorld& world) {
  std::vector<ContactForceRow> rows;
  for (std::size_t k = 0; k < world.forces.size(); ++k) {
    for (std::size_t f = 0; f < world.contacts[k].size(); ++f) {
      const Contact& c = world.contacts[k][f];
      rows.push_back({static_cast<int>(k), c.finger, c.point_in_object,
                      c.normal_in_object, world.forces[k].force_in_object[f],
                      world.forces[k].normal_n[f]});
    }
  }
  return rows;
}

ModularObjectTruth ToModularObjectTruth(const BoxWorld& world) {
  const ModularObject& object = world.object;
  ModularObjectTruth truth;
  truth.mass = {object.mass.mass_kg, object.mass.com_in_object,
                object.mass.inertia_about_com};
  truth.object_dims_m = object.options.dims;
  truth.shell_mass_kg = object.options.shell_mass_kg;
  truth.bar_mass_kg = object.options.BarDensity() * object.options.bar_dims.prod();
  truth.bar_dims_m = object.options.bar_dims;
  truth.cavities_x = object.options.cavities_x;
  truth.cavities_y = object.options.cavities_y;
  truth.filled_cavities = object.filled;
  for (const int c : object.filled) {
    truth.filled_cavity_centres_m.push_back(object.CavityCentre(c));
  }
  truth.gravity_m_s2 = world.options.forces.gravity;
  return truth;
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
  WriteForcesCsv(layout.Forces(), ToForceReadings(world));
  WriteModularObjectYaml(layout.ObjectConfig(), world.object.config);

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
  WriteModularObjectTruthYaml(truth.MassProperties(), ToModularObjectTruth(world));
  WriteContactForcesCsv(layout.TrueContactForces(), ToContactForceRows(world));
}

void WriteBoardPoses(const SessionLayout& layout, const std::string& camera,
                     const std::vector<Rigid3d>& cam_from_board) {
  PoseSequence poses;
  poses.transform = "cam_from_board";
  poses.num_steps = static_cast<int>(cam_from_board.size());
  for (std::size_t v = 0; v < cam_from_board.size(); ++v) {
    poses.Set(static_cast<int>(v), cam_from_board[v]);
  }
  WritePosesYaml(layout.TrueBoardPoses(camera), poses);
}

}  // namespace hoikit
