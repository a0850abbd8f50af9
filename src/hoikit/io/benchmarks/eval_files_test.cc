#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "hoikit/core/error.h"
#include "hoikit/io/benchmarks/bop_files.h"
#include "hoikit/io/benchmarks/fields_file.h"
#include "hoikit/io/benchmarks/eval_hand_files.h"
#include "hoikit/io/benchmarks/ply_reader.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

// Writes `text` to `name` in the test program's temporary folder; returns the path.
std::string Write(const std::string& name, const std::string& text) {
  static const testing::TempDir dir("eval_files_test");
  const std::string path = (dir / name).string();
  testing::WriteText(path, text);
  return path;
}

std::string Kp(double x) {
  std::string s = "[";
  for (int i = 0; i < 21; ++i)
    s += (i ? "," : "") + std::string("[") + std::to_string(x) + ",0,0]";
  return s + "]";
}

TEST(PredJson, ReadsFramesAndPythonNaN) {
  const std::string path = Write(
      "pred.json", "[[" + Kp(0.1) + "," + Kp(0.2) + "],[[[1,2,3]],[[NaN,0,-Infinity]]]]");
  const std::vector<HandFrame> f = ReadPredJson(path);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[1].keypoints(0, 20), 0.2);
  EXPECT_EQ(f[0].vertices.cols(), 1);
  EXPECT_TRUE(std::isnan(f[1].vertices(0, 0)));
  EXPECT_THROW(ReadPredJson(Write("empty.json", "  \n")), Error);
  EXPECT_THROW(ReadPredJson(Write("bad.json", "[[" + Kp(0.1) + "],[[[1,2]]]]")), Error);
  EXPECT_THROW(ReadPredJson("/nonexistent/pred.json"), Error);
}

// "field|message" of the error ReadPredJson throws on `text`.
std::string PredError(const std::string& text) {
  try {
    ReadPredJson(Write("pred_bad.json", text));
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    return e.where().field + "|" + e.message();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

TEST(PredJson, ErrorsNameTheListTheFrameAndThePoint) {
  const std::string kp = Kp(0.1);
  EXPECT_EQ(
      PredError("[[" + kp + "], [[[1, 2, 3], [1, 1e999, 0]]]]"),
      "[1][0][1]|not valid JSON: a malformed number, or one beyond a double's range");
  EXPECT_EQ(PredError("[[" + kp + ", [[1, \"a\", 0]]], []]"),
            "[0][1][0]|expected a number");
  EXPECT_EQ(PredError("[[" + kp + "], [], []]"),
            "|expected [keypoint lists, vertex lists] (pred.json)");
  EXPECT_EQ(PredError("[[" + kp + "]]"),
            "|expected [keypoint lists, vertex lists] (pred.json)");
  EXPECT_EQ(PredError("{\"xyz\": []}"),
            "|expected [keypoint lists, vertex lists] (pred.json)");
  EXPECT_EQ(PredError("[[" + kp + "], 3]"), "[1]|expected a list of frames");
  EXPECT_EQ(PredError("[[], []]"), "|no frames");
  EXPECT_EQ(PredError("[[" + kp + "], []] [1]"),
            "|not valid JSON: text after the JSON value");
  EXPECT_EQ(PredError("[[" + kp + ", " + kp),
            "[0]|not valid JSON: the file ends inside a list");
}

TEST(PointListsJson, ReadsFramesAndNamesTheFrameInErrors) {
  const std::vector<Eigen::Matrix3Xd> f =
      ReadPointListsJson(Write("xyz.json", "[" + Kp(0.1) + ", " + Kp(0.25) + "]\n"));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].cols(), 21);
  EXPECT_DOUBLE_EQ(f[1](0, 3), 0.25);
  try {
    ReadPointListsJson(Write("xyz_bad.json", "[" + Kp(0.1) + ", [[0, 0, []]]]"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "[1][0]");
    EXPECT_EQ(e.message(), "expected a number");
  }
  EXPECT_THROW(ReadPointListsJson(Write("xyz_empty.json", "[]")), Error);
}

TEST(DexYcbText, RefusesAnImageIdThatIsNoIntOrNotFinite) {
  for (const std::string id : {"1e300", "-1", "nan", "inf", "2.5"}) {
    std::string line = id;
    for (int i = 0; i < 63; ++i) line += ",0";
    try {
      ReadDexYcbText(Write("dex_id.txt", line + "\n"));
      ADD_FAILURE() << id;
    } catch (const Error& e) {
      EXPECT_EQ(e.where().line, 1) << id;
      EXPECT_EQ(e.where().field, "value 0") << id;
    }
  }
}

TEST(Ho3dToHoikit, FlipsYAndZAndReordersJoints) {
  HandFrame f;
  f.keypoints.resize(3, 21);
  for (int j = 0; j < 21; ++j) f.keypoints.col(j) = Eigen::Vector3d(j, 1, 2);
  f.vertices = Eigen::Matrix3Xd::Ones(3, 1);
  std::vector<HandFrame> frames = {f};
  Ho3dToHoikit(&frames);
  EXPECT_EQ(frames[0].keypoints(0, 1), 13);  // thumb CMC is HO-3D joint 13
  EXPECT_EQ(frames[0].keypoints(0, 4), 16);  // thumb tip
  EXPECT_EQ(frames[0].keypoints(0, 9), 4);   // middle MCP
  EXPECT_EQ(frames[0].keypoints(1, 0), -1);
  EXPECT_EQ(frames[0].keypoints(2, 0), -2);
  EXPECT_EQ(frames[0].vertices(1, 0), -1);
}

TEST(DexYcbText, ReadsMillimetresAndRefusesShortLines) {
  std::string line = "17";
  for (int i = 0; i < 63; ++i) line += "," + std::to_string(i);
  const DexYcbResults r = ReadDexYcbText(Write("dex.txt", line + "\n\n" + line + "\n"));
  ASSERT_EQ(r.image_ids.size(), 2u);
  EXPECT_EQ(r.image_ids[0], 17);
  EXPECT_DOUBLE_EQ(r.keypoints[0](2, 20), 0.062);
  try {
    ReadDexYcbText(Write("dex_bad.txt", line + "\n1,2,3\n"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(BopFiles, ResultsCsvSceneGtAndModelsInfo) {
  const std::string csv = Write("res.csv",
                                "scene_id,im_id,obj_id,score,R,t,time\n48,1,5,0.9,1 0 0 "
                                "0 1 0 0 0 1,10 20 300,-1\n");
  const std::vector<PoseRecord> est = ReadBopResultsCsv(csv, true);
  ASSERT_EQ(est.size(), 1u);
  EXPECT_EQ(est[0].scene_id, 48);
  EXPECT_DOUBLE_EQ(est[0].pose.translation.z(), 0.3);
  const std::string gt = Write(
      "scene_gt.json",
      R"({"1": [{"cam_R_m2c": [1,0,0,0,1,0,0,0,1], "cam_t_m2c": [0,0,500], "obj_id": 5}]})");
  const std::vector<PoseRecord> g = ReadBopSceneGt(gt, 48, true);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].image_id, 1);
  EXPECT_DOUBLE_EQ(g[0].pose.translation.z(), 0.5);
  const std::string info = Write(
      "models_info.json",
      R"({"5": {"diameter": 120.5, "symmetries_continuous": [{"axis": [0,0,1], "offset": [0,0,0]}]},
          "6": {"diameter": 80}})");
  const std::map<int, BopModelInfo> m = ReadBopModelsInfo(info, true);
  EXPECT_DOUBLE_EQ(m.at(5).diameter, 0.1205);
  EXPECT_TRUE(m.at(5).symmetric);
  EXPECT_FALSE(m.at(6).symmetric);
  EXPECT_THROW(ReadBopResultsCsv(Write("bad.csv", "1,2,3,0.5,1 0 0,1 2 3,0\n"), true),
               Error);
}

TEST(ReadPly, AsciiAndBinaryLittleEndianGiveTheSameMesh) {
  const std::string header =
      "ply\nformat %s 1.0\ncomment test\nelement vertex 4\nproperty float x\nproperty "
      "float y\nproperty float z\nproperty uchar red\nelement face 1\nproperty list "
      "uchar "
      "int vertex_indices\nend_header\n";
  char ascii_header[512], binary_header[512];
  std::snprintf(ascii_header, sizeof(ascii_header), header.c_str(), "ascii");
  std::snprintf(binary_header, sizeof(binary_header), header.c_str(),
                "binary_little_endian");
  const std::string ascii =
      std::string(ascii_header) + "0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n4 0 1 2 3\n";
  std::string binary = binary_header;
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& p : v) {
    binary.append(reinterpret_cast<const char*>(p), 12);
    binary.push_back(7);
  }
  binary.push_back(4);
  for (const int i : {0, 1, 2, 3}) binary.append(reinterpret_cast<const char*>(&i), 4);
  const TriangleMesh a = ReadPly(Write("a.ply", ascii), 1e-3);
  const TriangleMesh b = ReadPly(Write("b.ply", binary), 1e-3);
  ASSERT_EQ(a.vertices.cols(), 4);
  ASSERT_EQ(a.faces.cols(), 2);  // the quad is fanned into two triangles
  EXPECT_TRUE(a.vertices.isApprox(b.vertices));
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_DOUBLE_EQ(a.vertices(0, 2), 1e-3);
  EXPECT_THROW(ReadPly(Write("c.ply", "ply\nformat binary_big_endian 1.0\nend_header\n")),
               Error);
  EXPECT_THROW(ReadPly(Write("d.ply", std::string(binary_header) + "abc")), Error);
}

TEST(FieldsJson, ReadsNamedFields) {
  const std::vector<FieldFrame> f = ReadFieldsJson(Write(
      "fields.json", R"({"frames": [{"frame": 3, "fields": {"rt": [0.01, 0.1]}}]})"));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].frame, 3);
  EXPECT_DOUBLE_EQ(f[0].fields.at("rt")[1], 0.1);
}

}  // namespace
}  // namespace hoikit
