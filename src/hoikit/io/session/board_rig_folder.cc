#include "hoikit/io/session/board_rig_folder.h"

#include <cassert>
#include <charconv>
#include <cmath>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/session/session.h"

namespace hoikit {
namespace fs = std::filesystem;

fs::path BoardRigFolder::Description() const { return root / "board_rig.yaml"; }
fs::path BoardRigFolder::ImagesDir(const std::string& camera) const {
  return root / "images" / camera;
}
fs::path BoardRigFolder::Image(const std::string& camera, int moment) const {
  return ImagesDir(camera) / (IndexName(moment) + ".png");
}
fs::path BoardRigFolder::GroundTruthDir() const { return root / "ground_truth"; }
fs::path BoardRigFolder::TrueRig() const { return GroundTruthDir() / "rig.yaml"; }
fs::path BoardRigFolder::TrueIntrinsics(const std::string& camera) const {
  return GroundTruthDir() / "intrinsics" / (camera + ".yaml");
}
fs::path BoardRigFolder::TrueBoardPoses() const {
  return GroundTruthDir() / "board_poses.yaml";
}
fs::path BoardRigFolder::TrueCorners(const std::string& camera, int moment) const {
  return GroundTruthDir() / "calib" / camera / (IndexName(moment) + ".csv");
}
fs::path BoardRigFolder::Visibility() const {
  return GroundTruthDir() / "visibility.csv";
}

void BoardRigDescription::Check() const {
  const auto fail = [](const std::string& what, const std::string& field) {
    ThrowBadInput(what, {"", 0, field});
  };
  CheckCameraNames(cameras, "camera_names");
  if (image_width <= 0 || image_height <= 0) {
    fail("the image size must be positive",
         image_width <= 0 ? "image_width" : "image_height");
  }
  if (moments <= 0) fail("must be positive", "moments");
  if (!std::isfinite(board_margin_m) || board_margin_m < 0.0) {
    fail("must be a non-negative number of metres", "board_margin_m");
  }
  try {
    board.Check();
  } catch (const Error& e) {
    fail(e.message(), "board");
  }
}

void WriteBoardRigDescription(const fs::path& path, const BoardRigDescription& d) {
  d.Check();
  YamlWriter w(path);
  w.Comment(
      " Synthetic shared-board rig calibration sequence (hoikit simulate board-rig).");
  w.Comment(
      " images/<camera>/NNN.png: moment NNN seen by every camera (same file name).");
  w.Comment(
      " ground_truth/rig.yaml: intrinsics and cam_from_ref (metres; ref = first "
      "camera).");
  w.String("description",
           "Cameras on an arc converging on a working volume, a board moved through "
           "it; greyscale 8-bit PNG images, docs/sim_board_rig.md");
  w.String("source", d.source);
  // As text: FileStorage integers are 32-bit, seeds are 64-bit.
  w.String("seed", std::to_string(d.seed));
  w.String("board", d.board.ToString());
  w.Double("board_margin_m", d.board_margin_m);
  w.fs() << "camera_names"
         << "[";
  for (const std::string& name : d.cameras) w.fs() << name;
  w.fs() << "]";
  w.fs() << "image_width" << d.image_width;
  w.fs() << "image_height" << d.image_height;
  w.fs() << "moments" << d.moments;
  std::string command = "hoikit calibrate";
  for (const std::string& name : d.cameras) {
    command += " --images " + name + "=DIR/images/" + name;
  }
  command += " --board " + d.board.ToString() + " --out DIR/results/rig.yaml";
  w.String("calibrate_command", command);
  w.String("compare_command",
           "hoikit compare --rig DIR/results/rig.yaml --truth DIR/ground_truth/rig.yaml");
  w.Commit();
}

BoardRigDescription ReadBoardRigDescription(const fs::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  BoardRigDescription d;
  if (root.Has("source")) d.source = root.String("source");
  const std::string seed = root.String("seed");
  const auto [end, ec] = std::from_chars(seed.data(), seed.data() + seed.size(), d.seed);
  if (ec != std::errc() || end != seed.data() + seed.size()) {
    root.Fail("seed", "expected a non-negative integer, found '" + seed + "'");
  }
  try {
    d.board = CalibrationBoard::Parse(root.String("board"));
  } catch (const Error& e) {
    root.Fail("board", e.message(), "e.g. \"chessboard:9x6:0.03\"");
  }
  d.board_margin_m = root.Double("board_margin_m");
  d.cameras = root.Strings("camera_names");
  d.image_width = root.Int("image_width");
  d.image_height = root.Int("image_height");
  d.moments = root.Int("moments");
  try {
    d.Check();
  } catch (const Error& e) {
    root.Fail(e.where().field, e.message());
  }
  return d;
}

}  // namespace hoikit
