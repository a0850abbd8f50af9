// The dataset export's files: SHA-256 digests as sha256sum prints them, the manifest's
// round trip and refusals, the index's lines.
#include <gtest/gtest.h>

#include "hoikit/io/dataset/dataset_index.h"
#include "hoikit/io/dataset/dataset_manifest.h"
#include "hoikit/io/dataset/file_sha256.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

// FIPS 180-2's test vectors.
TEST(FileSha256, KnownDigests) {
  TempDir dir;
  WriteText(dir / "abc", "abc");
  WriteText(dir / "empty", "");
  EXPECT_EQ(Sha256OfFile(dir / "abc").sha256,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256OfFile(dir / "abc").bytes, 3u);
  EXPECT_EQ(Sha256OfFile(dir / "empty").sha256,
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_THROW(Sha256OfFile(dir / "none"), Error);
}

TEST(DatasetManifest, RoundTripAndRefusals) {
  TempDir dir;
  DatasetManifest m;
  m.samples = 20;
  m.sessions["box1"] = {"/data/box1", 20};
  m.files["box1/session.yaml"] = {std::string(64, 'a'), 123};
  WriteDatasetManifest(dir / "manifest.json", m);
  const DatasetManifest read = ReadDatasetManifest(dir / "manifest.json");
  EXPECT_EQ(read.samples, 20);
  EXPECT_EQ(read.sessions.at("box1").source, "/data/box1");
  EXPECT_EQ(read.files.at("box1/session.yaml").sha256, std::string(64, 'a'));
  EXPECT_EQ(read.files.at("box1/session.yaml").bytes, 123u);

  const std::string file = (dir / "bad.json").string();
  WriteText(dir / "bad.json",
            R"({"format": "hoikit-dataset", "version": 1, "samples": 0, "sessions": {},
                "files": {"a.png": {"sha256": "xyz", "bytes": 1}}})");
  EXPECT_EQ(ErrorMessage([&] { ReadDatasetManifest(file); }),
            file + ": files.a.png.sha256: sha256 is not 64 lowercase hex digits");
  WriteText(dir / "bad.json",
            R"({"format": "hoikit-dataset", "version": 1, "samples": 0, "sessions": {},
                "files": {"../x.png": {"sha256": ")" +
                std::string(64, 'b') + R"(", "bytes": 1}}})");
  EXPECT_EQ(ErrorMessage([&] { ReadDatasetManifest(file); }),
            file + ": files.../x.png: not a path under DIR");
  WriteText(dir / "bad.json", R"({"format": "hoikit-dataset", "version": 2})");
  EXPECT_NE(
      ErrorMessage([&] { ReadDatasetManifest(file); }).find("version: unknown version"),
      std::string::npos);
  WriteText(dir / "bad.json", R"({"format": "other"})");
  EXPECT_EQ(ErrorMessage([&] { ReadDatasetManifest(file); }),
            file + ": format: not a hoikit dataset manifest");
}

TEST(DatasetIndex, SampleLinesReadBack) {
  TempDir dir;
  DatasetSample s;
  s.session = "box1";
  s.step = 7;
  s.rotation_rad = 0.1 + 1.0 / 3.0;
  s.box_from_object(0, 3) = 1.0 / 7.0;
  s.forces["thumb"].reading_n = 4.0123;
  s.in_object.mass_kg = 0.13222;
  const nlohmann::json j = DatasetSampleJson(s);
  EXPECT_EQ(j["id"], "box1/step_007");
  EXPECT_TRUE(j["forces"]["thumb"]["raw"].is_null());
  EXPECT_TRUE(j["rig"].is_null());
  WriteDatasetIndex(dir / "index.jsonl", {j});
  const std::vector<DatasetIndexLine> lines = ReadDatasetIndex(dir / "index.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].session, "box1");
  EXPECT_EQ(lines[0].step, 7);
  // Every double reads back to the same bits.
  EXPECT_EQ(lines[0].value["rotation_rad"].get<double>(), s.rotation_rad);
  EXPECT_EQ(lines[0].value["box_from_object"][0][3].get<double>(), 1.0 / 7.0);

  const std::string file = (dir / "twice.jsonl").string();
  WriteDatasetIndex(dir / "twice.jsonl", {j, j});
  EXPECT_EQ(ErrorMessage([&] { ReadDatasetIndex(file); }),
            file + ":2: sample box1/step_007 appears twice");
  WriteText(dir / "twice.jsonl", "{\"session\": \"a\"}\n");
  EXPECT_EQ(ErrorMessage([&] { ReadDatasetIndex(file); }),
            file + ":1: step: no integer \"step\"");
}

}  // namespace
}  // namespace hoikit
