// session.yaml: SessionSpec plus documentation keys (units, frames, files) so that the
// file explains the session to a reader who has only the folder.
#include <cmath>
#include <numbers>
#include <string>

#include "hoikit/core/error.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/base/yaml_key_line.h"
#include "hoikit/io/session/session.h"

namespace hoikit {
namespace {

void WriteStrings(cv::FileStorage& fs, const std::string& key,
                  const std::vector<std::string>& values) {
  fs << key << "[:";
  for (const std::string& v : values) fs << v;
  fs << "]";
}

void WriteDocumentation(YamlWriter& w) {
  cv::FileStorage& fs = w.fs();
  fs << "units"
     << "{";
  fs << "length"
     << "metres";
  fs << "angle"
     << "radians";
  fs << "time"
     << "seconds";
  fs << "force"
     << "newtons";
  fs << "mass"
     << "kilograms";
  fs << "pixel"
     << "OpenCV convention: (0, 0) is the centre of the top-left pixel";
  fs << "}";
  fs << "frames"
     << "{";
  fs << "box"
     << "the acquisition box (rig, world) frame; marker map markers/box.csv";
  fs << "object"
     << "the frame of the test object; marker map markers/object.csv";
  fs << "finger"
     << "the frame of each fingertip; markers/fingertips.csv, column part";
  fs << "camera"
     << "OpenCV: x right, y down, z forward (optical axis)";
  fs << "board"
     << "docs/boards.md: chessboard origin at the first inner corner, x along a row, "
        "y along a column, z = x cross y; ChArUco at the top-left outer corner; "
        "AprilGrid at tag 0's bottom-left corner, y up";
  fs << "transforms"
     << "A_from_B maps points in B to A: x_in_A = R x_in_B + t, 4x4 "
        "[R t; 0 0 0 1] row-major";
  fs << "}";
  fs << "files"
     << "{";
  fs << "calib"
     << "calib/<camera>/NNN.png: board views per camera";
  fs << "capture"
     << "capture/step_NNN/<camera>.png: one image per rotation step and camera";
  fs << "forces"
     << "capture/forces.csv: fingertip force readings per step";
  fs << "object"
     << "object.yaml: the modular object's configuration (hoikit mass)";
  fs << "ground_truth"
     << "ground_truth/: exact answers of a synthetic session (intrinsics/, "
        "rig.yaml, object_poses.yaml, fingertip_poses.yaml, corners)";
  fs << "results"
     << "results/: what hoikit calibrate, locate and track computed";
  fs << "formats"
     << "docs/formats.md of hoikit";
  fs << "}";
}

// "chessboard", "charuco", "aprilgrid": the kind as the spec text starts.
std::string BoardTypeName(const CalibrationBoard& board) {
  const std::string text = board.ToString();
  return text.substr(0, text.find(':'));
}

// The board map: a chessboard from `cols`, `rows`, `square_m` when `cols` is there
// (a `spec` beside them must be the same board), else any kind from `spec`, the
// --board text. Errors name the file, the key and its line.
[[noreturn]] void FailAt(const YamlNode& node, const std::string& key,
                         const std::string& what, const std::string& hint = {}) {
  const std::string path = node.PathOf(key);
  ThrowBadInput(what, {node.file(), YamlKeyLineInFile(node.file(), path), path}, hint);
}

CalibrationBoard ReadBoard(const YamlNode& node) {
  const auto fail = [&node](const std::string& key, const std::string& what,
                            const std::string& hint = {}) { FailAt(node, key, what, hint); };
  const std::string type = node.Has("type") ? node.String("type") : "";
  const auto parse_spec = [&node]() -> CalibrationBoard {
    const std::string text = node.String("spec");
    try {
      CalibrationBoard board = CalibrationBoard::Parse(text);
      board.Check();
      return board;
    } catch (const Error& e) {
      FailAt(node, "spec", e.message(), e.hint());
    }
  };
  if (node.Has("cols")) {
    const Chessboard chessboard{node.Int("cols"), node.Int("rows"), node.Double("square_m")};
    if (!type.empty() && type != "chessboard") {
      fail("type", "'" + type + "' with the chessboard keys cols, rows, square_m",
           "give a " + type + " board by its spec alone");
    }
    try {
      chessboard.Check();  // an invalid one is reported by SessionSpec::Check
    } catch (const Error&) {
      return chessboard;
    }
    if (node.Has("spec") && parse_spec().ToString() != chessboard.ToString()) {
      fail("spec", "'" + node.String("spec") + "' is not the board of cols, rows and "
                   "square_m (" + chessboard.ToString() + ")");
    }
    return chessboard;
  }
  if (!node.Has("spec")) {
    fail("spec", "missing: the board needs its spec (or cols, rows, square_m for a "
                 "chessboard)",
         "write it as --board takes it, e.g. spec: \"charuco:9x7:0.06:0.045:DICT_6X6_1000\"");
  }
  const CalibrationBoard board = parse_spec();
  if (!type.empty() && type != BoardTypeName(board)) {
    fail("type", "'" + type + "' but the spec is a " + board.Description() + " (" +
                     board.ToString() + ")");
  }
  return board;
}

}  // namespace

void WriteSessionSpec(const std::filesystem::path& path, const SessionSpec& spec) {
  try {
    spec.Check();
  } catch (const Error& e) {
    throw Error(ErrorKind::kInternal,
                "refusing to write an invalid session: " + e.message(),
                {path.string(), 0, e.where().field});
  }
  YamlWriter w(path);
  cv::FileStorage& fs = w.fs();
  w.Comment(" hoikit capture session: what was captured and how (docs/formats.md).");
  w.Comment(" SI units; transforms are named target_from_source.");
  fs << "format"
     << "hoikit-session";
  fs << "format_version" << 1;
  w.String("description", spec.description);
  w.String("source", spec.source);
  fs << "synthetic" << (spec.synthetic ? 1 : 0);
  WriteStrings(fs, "cameras", spec.cameras);
  fs << "image_width" << spec.image_width;
  fs << "image_height" << spec.image_height;
  fs << "markers"
     << "{";
  w.String("aruco_dictionary", spec.aruco_dictionary);
  w.Double("marker_side_m", spec.marker_side_m);
  fs << "box"
     << "markers/box.csv";
  fs << "object"
     << "markers/object.csv";
  fs << "fingertips"
     << "markers/fingertips.csv";
  fs << "}";
  fs << "board"
     << "{";
  if (const Chessboard* chessboard = spec.board.chessboard()) {
    fs << "type"
       << "chessboard";
    fs << "cols" << chessboard->cols;
    fs << "rows" << chessboard->rows;
    w.Double("square_m", chessboard->square_m);
  } else {
    fs << "type" << BoardTypeName(spec.board);
  }
  fs << "spec" << spec.board.ToString();
  fs << "}";
  fs << "calib_views" << spec.calib_views;
  fs << "capture"
     << "{";
  fs << "num_steps" << spec.num_steps;
  w.Double("step_rotation_rad", spec.step_rotation_rad);
  w.Double("step_rotation_deg", spec.step_rotation_rad * 180.0 / std::numbers::pi);
  fs << "}";
  WriteStrings(fs, "fingertips", spec.fingertips);
  WriteDocumentation(w);
  w.Commit();
}

SessionSpec ReadSessionSpec(const std::filesystem::path& path) {
  const YamlFile file(path);
  const YamlNode root = YamlNode::Root(file);
  if (root.String("format") != "hoikit-session") {
    root.Fail("format", "expected hoikit-session");
  }
  const int version = root.Int("format_version");
  if (version != 1) {
    root.Fail("format_version", "unsupported version " + std::to_string(version),
              "this hoikit reads format_version 1");
  }
  SessionSpec spec;
  if (root.Has("description")) spec.description = root.String("description");
  if (root.Has("source")) spec.source = root.String("source");
  if (root.Has("synthetic")) spec.synthetic = root.Int("synthetic") != 0;
  spec.cameras = root.Strings("cameras");
  spec.image_width = root.Int("image_width");
  spec.image_height = root.Int("image_height");
  const YamlNode markers = root.Child("markers");
  spec.aruco_dictionary = markers.String("aruco_dictionary");
  spec.marker_side_m = markers.Double("marker_side_m");
  spec.board = ReadBoard(root.Child("board"));
  if (root.Has("calib_views")) spec.calib_views = root.Int("calib_views");
  const YamlNode capture = root.Child("capture");
  spec.num_steps = capture.Int("num_steps");
  spec.step_rotation_rad = capture.Double("step_rotation_rad");
  if (root.Has("fingertips")) spec.fingertips = root.Strings("fingertips");
  try {
    spec.Check();
  } catch (const Error& e) {
    const std::string& key = e.where().field;
    ThrowBadInput(e.message(), {file.path(), YamlKeyLineInFile(file.path(), key), key});
  }
  return spec;
}

}  // namespace hoikit
