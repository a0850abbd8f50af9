#include "hoikit/io/session/session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <opencv2/core.hpp>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

SessionSpec BoxSpec() {
  SessionSpec spec;
  spec.description =
      "synthetic acquisition box: 4 cameras, 20 steps # of 18 deg, \"quoted\"";
  spec.source = "hoikit simulate box --seed 1";
  spec.synthetic = true;
  spec.cameras = {"left", "right", "top", "front"};
  spec.image_width = 1920;
  spec.image_height = 1080;
  spec.aruco_dictionary = "DICT_4X4_250";
  spec.marker_side_m = 0.07 / 3.0;
  spec.board = Chessboard{9, 6, 0.03};
  spec.calib_views = 24;
  spec.num_steps = 20;
  spec.step_rotation_rad = 2.0 * std::numbers::pi / 20.0;
  spec.fingertips = {"thumb", "index", "middle", "pinky"};
  return spec;
}

TEST(SessionLayout, PathsOfTheDesign) {
  const SessionLayout s("/data/s1");
  EXPECT_EQ(s.SessionYaml(), "/data/s1/session.yaml");
  EXPECT_EQ(s.BoxMarkers(), "/data/s1/markers/box.csv");
  EXPECT_EQ(s.ObjectMarkers(), "/data/s1/markers/object.csv");
  EXPECT_EQ(s.FingertipMarkers(), "/data/s1/markers/fingertips.csv");
  EXPECT_EQ(s.CalibImage("left", 7), "/data/s1/calib/left/007.png");
  EXPECT_EQ(s.CaptureImage(12, "top"), "/data/s1/capture/step_012/top.png");
  EXPECT_EQ(s.Forces(), "/data/s1/capture/forces.csv");
  EXPECT_EQ(s.GroundTruth().Intrinsics("front"),
            "/data/s1/ground_truth/intrinsics/front.yaml");
  EXPECT_EQ(s.GroundTruth().Rig(), "/data/s1/ground_truth/rig.yaml");
  EXPECT_EQ(s.GroundTruth().ObjectPoses(), "/data/s1/ground_truth/object_poses.yaml");
  EXPECT_EQ(s.Results().FingertipPoses(), "/data/s1/results/fingertip_poses.yaml");
  EXPECT_EQ(s.Results().Contacts(), "/data/s1/results/contacts.csv");
  EXPECT_EQ(s.GroundTruth().MassProperties(),
            "/data/s1/ground_truth/mass_properties.yaml");
  EXPECT_EQ(s.TrueCalibCorners("left", 3), "/data/s1/ground_truth/calib/left/003.csv");
  EXPECT_EQ(s.TrueCaptureCorners(0, "right"),
            "/data/s1/ground_truth/capture/step_000/right.csv");
  EXPECT_EQ(s.Scene(), "/data/s1/results/scene.mlp");
  EXPECT_EQ(IndexName(1234), "1234");
  EXPECT_EQ(StepName(5), "step_005");
}

TEST(SessionLayout, ListsCalibImagesSorted) {
  TempDir dir;
  const SessionLayout s(dir.path());
  EXPECT_TRUE(s.ListCalibImages("left").empty());
  std::filesystem::create_directories(s.CalibDir("left"));
  for (const char* name : {"010.png", "002.PNG", "001.jpg", "notes.txt", "000.png"}) {
    WriteText(s.CalibDir("left") / name, "x");
  }
  const auto images = s.ListCalibImages("left");
  ASSERT_EQ(images.size(), 4u);
  EXPECT_EQ(images[0].filename(), "000.png");
  EXPECT_EQ(images[1].filename(), "001.jpg");
  EXPECT_EQ(images[2].filename(), "002.PNG");
  EXPECT_EQ(images[3].filename(), "010.png");
}

TEST(SessionLayout, ListsStepsPresentOnDisk) {
  TempDir dir;
  const SessionLayout s(dir.path());
  EXPECT_TRUE(s.ListSteps().empty());
  for (int step : {12, 0, 3}) std::filesystem::create_directories(s.StepDir(step));
  std::filesystem::create_directories(s.CaptureDir() / "step_x");
  std::filesystem::create_directories(s.CaptureDir() / "step_0007");
  WriteText(s.Forces(), "step,finger,force_n\n");
  EXPECT_EQ(s.ListSteps(), (std::vector<int>{0, 3, 12}));
}

TEST(SessionSpec, RoundTripAndSelfDocumentation) {
  TempDir dir;
  const SessionSpec spec = BoxSpec();
  WriteSessionSpec(dir / "session.yaml", spec);
  const SessionSpec read = ReadSessionSpec(dir / "session.yaml");
  EXPECT_EQ(read.description, spec.description);
  EXPECT_EQ(read.source, spec.source);
  EXPECT_TRUE(read.synthetic);
  EXPECT_EQ(read.cameras, spec.cameras);
  EXPECT_EQ(read.image_width, 1920);
  EXPECT_EQ(read.image_height, 1080);
  EXPECT_EQ(read.aruco_dictionary, "DICT_4X4_250");
  EXPECT_EQ(read.marker_side_m, spec.marker_side_m);
  ASSERT_NE(read.board.chessboard(), nullptr);
  EXPECT_EQ(read.board.chessboard()->cols, 9);
  EXPECT_EQ(read.board.chessboard()->rows, 6);
  EXPECT_EQ(read.board.chessboard()->square_m, 0.03);
  EXPECT_EQ(read.calib_views, 24);
  EXPECT_EQ(read.num_steps, 20);
  EXPECT_EQ(read.step_rotation_rad, spec.step_rotation_rad);
  EXPECT_EQ(read.fingertips, spec.fingertips);

  const std::string text = ReadText(dir / "session.yaml");
  for (const char* key : {"units:", "frames:", "files:", "spec: \"chessboard:9x6:0.03\"",
                          "step_rotation_deg: 18."}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  }
  cv::FileStorage fs((dir / "session.yaml").string(), cv::FileStorage::READ);
  EXPECT_EQ(static_cast<std::string>(fs["units"]["length"]), "metres");
  EXPECT_EQ(static_cast<int>(fs["board"]["cols"]), 9);
}

TEST(SessionSpec, StringsThatLookLikeOtherThingsStayStrings) {
  TempDir dir;
  for (const char* text :
       {"42", "", "-1.5e3", "[ a, b ]", "{ x: 1 }", "yes", "# not a comment", "a: b",
        ".Nan", "tab\there", "line\\n", "'single'"}) {
    SessionSpec spec = BoxSpec();
    spec.description = text;
    spec.source = text;
    SCOPED_TRACE(text);
    WriteSessionSpec(dir / "s.yaml", spec);
    SessionSpec read;
    try {
      read = ReadSessionSpec(dir / "s.yaml");
    } catch (const Error& e) {
      ADD_FAILURE() << e.what() << "\n" << ReadText(dir / "s.yaml").substr(0, 300);
      continue;
    }
    EXPECT_EQ(read.description, text);
    EXPECT_EQ(read.source, text);
  }
}

TEST(SessionSpec, BadFilesNameFileAndKey) {
  TempDir dir;
  const auto path = dir / "session.yaml";
  WriteSessionSpec(path, BoxSpec());
  const std::string good = ReadText(path);
  const std::string p = path.string();

  // The checks of the values read name the key's line too (io/base/yaml_key_line.h).
  const auto line_of = [&good](const std::string& key) {
    const std::size_t at = good.find("\n" + key + ":");
    EXPECT_NE(at, std::string::npos) << key;
    return std::to_string(1 + std::count(good.begin(), good.begin() + at + 1, '\n'));
  };
  std::string text = good;
  text.replace(text.find("cols: 9"), 7, "cols: 1");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ":" + line_of("board") +
                ": board: a chessboard needs at least 2x2 inner corners, got 1x6");

  text = good;
  text.replace(text.find("top,"), 4, "left,");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ":" + line_of("cameras") + ": cameras: camera 'left' appears twice");

  text = good;
  text.replace(text.find("[ thumb,"), 8, "[ thumb tip,");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ":" + line_of("fingertips") +
                ": fingertips: fingertip 'thumb tip' is not a plain name (letters, "
                "digits, _ and -, starting with a letter or _)");

  text = good;
  text.replace(text.find("[ thumb,"), 8, "[ index,");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ":" + line_of("fingertips") + ": fingertips: fingertip 'index' appears twice");

  text = good;
  text.replace(text.find("num_steps: 20"), 13, "num_steps: many");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ": capture.num_steps: expected an integer, found a string");

  text = good;
  text.replace(text.find("format_version: 1"), 17, "format_version: 9");
  WriteText(path, text);
  EXPECT_EQ(ErrorMessage([&] { ReadSessionSpec(path); }),
            p + ": format_version: unsupported version 9 (hint: this hoikit reads "
                "format_version 1)");

  SessionSpec bad = BoxSpec();
  bad.cameras.push_back("cam 5");
  EXPECT_NE(
      ErrorMessage([&] { WriteSessionSpec(path, bad); }, ErrorKind::kInternal)
          .find("cameras: refusing to write an invalid session: camera name 'cam 5'"),
      std::string::npos);
}

TEST(SessionSpec, BoardsOfEveryKindByTheirSpec) {
  TempDir dir;
  for (const char* board : {"charuco:9x7:0.06:0.045:DICT_6X6_1000",
                            "charuco:6x4:0.04:0.03:DICT_4X4_50:legacy",
                            "aprilgrid:6x5:0.07:0.3"}) {
    SCOPED_TRACE(board);
    SessionSpec spec = BoxSpec();
    spec.board = CalibrationBoard::Parse(board);
    WriteSessionSpec(dir / "s.yaml", spec);
    const std::string text = ReadText(dir / "s.yaml");
    EXPECT_NE(text.find("spec: \"" + std::string(board) + "\""), std::string::npos) << text;
    EXPECT_EQ(text.find("cols:"), std::string::npos) << text;  // the spec alone
    EXPECT_EQ(ReadSessionSpec(dir / "s.yaml").board.ToString(), board);
  }
  // A hand-written board map with the spec alone, no type.
  std::string text = ReadText(dir / "s.yaml");
  const std::size_t at = text.find("   type: aprilgrid\n");
  ASSERT_NE(at, std::string::npos) << text;
  text.erase(at, std::string("   type: aprilgrid\n").size());
  WriteText(dir / "s.yaml", text);
  EXPECT_EQ(ReadSessionSpec(dir / "s.yaml").board.ToString(), "aprilgrid:6x5:0.07:0.3");
}

TEST(SessionSpec, BadBoardSpecsNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "session.yaml";
  SessionSpec spec = BoxSpec();
  spec.board = CalibrationBoard::Parse("charuco:9x7:0.06:0.045:DICT_6X6_1000");
  WriteSessionSpec(path, spec);
  const std::string good = ReadText(path);
  const std::string p = path.string();
  const std::string line = std::to_string(
      1 + std::count(good.begin(), good.begin() + good.find("   spec:"), '\n'));
  const auto with_spec = [&](const std::string& board) {
    std::string text = good;
    const std::string old = "\"charuco:9x7:0.06:0.045:DICT_6X6_1000\"";
    text.replace(text.find(old), old.size(), "\"" + board + "\"");
    WriteText(path, text);
    return ErrorMessage([&] { ReadSessionSpec(path); });
  };
  // A marker not smaller than its square; a dictionary too small for the board.
  EXPECT_NE(with_spec("charuco:9x7:0.06:0.06:DICT_6X6_1000")
                .find(p + ":" + line + ": board.spec: board 'charuco:9x7:0.06:0.06:"
                               "DICT_6X6_1000': "),
            std::string::npos);
  EXPECT_NE(with_spec("charuco:12x12:0.05:0.04:DICT_4X4_50").find("board.spec: "),
            std::string::npos);
  EXPECT_NE(with_spec("charuco:12x12:0.05:0.04:DICT_4X4_50").find("72"), std::string::npos);
  EXPECT_NE(with_spec("charuco:9x7:0.06").find(p + ":" + line + ": board.spec: invalid board"),
            std::string::npos);
  EXPECT_NE(with_spec("hexgrid:9x7:0.06").find("board.spec: invalid board 'hexgrid:9x7:0.06'"),
            std::string::npos);
  // The type must be the spec's kind.
  std::string text = good;
  text.replace(text.find("type: charuco"), 13, "type: aprilgrid");
  WriteText(path, text);
  EXPECT_NE(ErrorMessage([&] { ReadSessionSpec(path); })
                .find(": board.type: 'aprilgrid' but the spec is a ChArUco board"),
            std::string::npos);
  // A chessboard's spec beside its sizes must be the same board.
  WriteSessionSpec(path, BoxSpec());
  text = ReadText(path);
  const std::string spec_text = "\"chessboard:9x6:0.03\"";
  text.replace(text.find(spec_text), spec_text.size(), "\"chessboard:8x6:0.03\"");
  WriteText(path, text);
  EXPECT_NE(ErrorMessage([&] { ReadSessionSpec(path); })
                .find(": board.spec: 'chessboard:8x6:0.03' is not the board of cols, rows "
                      "and square_m (chessboard:9x6:0.03)"),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
