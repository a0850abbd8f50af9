#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "hoikit/io/batch/batch_manifest.h"
#include "hoikit/io/batch/batch_table.h"
#include "hoikit/io/batch/session_files.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(BatchManifest, RoundTripsAndAMissingOneIsEmpty) {
  testing::TempDir dir;
  EXPECT_TRUE(ReadBatchManifest(BatchManifestPath(dir / "s")).stages.empty());
  BatchManifest m;
  m.key = "run |  | hoikit 1";
  StageRecord& r = m.Upsert("run");
  r.status = StageStatus::kFailed;
  r.exit_code = 3;
  r.seconds = 1.5;
  r.started = "2026-12-17T07:00:00Z";
  r.log = "run.log";
  r.summary = {{"a", 1}};
  m.files.push_back({"capture/x.png", 12, -5, std::string(64, 'a')});
  WriteBatchManifest(BatchManifestPath(dir / "s"), m);
  const BatchManifest back = ReadBatchManifest(BatchManifestPath(dir / "s"));
  EXPECT_EQ(back.key, m.key);
  ASSERT_EQ(back.stages.size(), 1u);
  EXPECT_EQ(back.stages[0].status, StageStatus::kFailed);
  EXPECT_EQ(back.stages[0].exit_code, 3);
  EXPECT_EQ(back.stages[0].summary, m.stages[0].summary);
  ASSERT_EQ(back.files.size(), 1u);
  EXPECT_EQ(back.files[0].mtime_ns, -5);
  EXPECT_TRUE(back.files[0].SameContent(m.files[0]));
}

TEST(BatchManifest, AMalformedOneNamesTheFileAndKey) {
  testing::TempDir dir;
  const fs::path path = BatchManifestPath(dir / "s");
  testing::WriteText(path,
                     R"({"format": "hoikit-batch-manifest", "version": 1, "key": "k",
                         "stages": [{"stage": "run", "status": "done"}], "files": []})");
  EXPECT_THAT(testing::ErrorMessage([&] { ReadBatchManifest(path); }),
              HasSubstr(path.string() + ": stages[0].status: unknown status \"done\""));
  testing::WriteText(path, R"({"format": "other"})");
  EXPECT_THAT(testing::ErrorMessage([&] { ReadBatchManifest(path); }),
              HasSubstr("not a hoikit batch manifest"));
}

TEST(SessionFiles, ListsEveryFileButTheBatchFolderAndSeesContentChanges) {
  testing::TempDir dir;
  testing::WriteText(dir / "s" / "b.txt", "one");
  testing::WriteText(dir / "s" / "a" / "c.txt", "two");
  testing::WriteText(dir / "s" / kBatchFolder / "manifest.json", "{}");
  const std::vector<FileStamp> first = StampSessionFiles(dir / "s");
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].path, "a/c.txt");
  EXPECT_EQ(first[1].path, "b.txt");
  EXPECT_EQ(first[1].sha256,  // sha256sum of "one"
            "7692c3ad3540bb803c020b3aee66cd8887123234ea0c6e7143c0add73ff431ed");
  EXPECT_TRUE(SameFiles(StampSessionFiles(dir / "s", first), first));
  testing::WriteText(dir / "s" / "b.txt", "eno");
  EXPECT_FALSE(SameFiles(StampSessionFiles(dir / "s", first), first));
}

TEST(SessionFiles, ReusesADigestOnlyWhenSizeAndTimeAgree) {
  testing::TempDir dir;
  testing::WriteText(dir / "s" / "f", "one");
  std::vector<FileStamp> stamps = StampSessionFiles(dir / "s");
  stamps[0].sha256 = "recorded";  // a digest the file's bytes cannot have
  EXPECT_EQ(StampSessionFiles(dir / "s", stamps)[0].sha256, "recorded");
  stamps[0].mtime_ns += 1;
  EXPECT_NE(StampSessionFiles(dir / "s", stamps)[0].sha256, "recorded");
}

TEST(BatchTable, FlattensEachStagesFiguresIntoColumns) {
  BatchSessionResult a;
  a.session = "data/a";
  a.status = SessionStatus::kOk;
  a.stages.push_back({"run", StageStatus::kOk, 0, 2.0, "", "run.log",
                      {{"track", {{"steps", 3}, {"name", "x,y"}}}, {"list", {1, 2}}}});
  BatchSessionResult b;
  b.session = "data/b";
  b.status = SessionStatus::kFailed;
  b.failed_stage = "run";
  b.exit_code = 3;
  b.stages.push_back({"run", StageStatus::kFailed, 3, 0.5, "", "run.log",
                      {{"ok", false}, {"rms", 0.25}}});
  EXPECT_EQ(BatchTableCsv({a, b}),
            "session,status,failed_stage,exit_code,seconds,run.track.name,run.track.steps,"
            "run.ok,run.rms\n"
            "data/a,ok,,0,2.000,\"x,y\",3,,\n"
            "data/b,failed,run,3,0.500,,,false,0.25\n");
  const nlohmann::json j = BatchTableJson({a, b});
  EXPECT_EQ(j["counts"]["ok"], 1);
  EXPECT_EQ(j["counts"]["failed"], 1);
  EXPECT_EQ(j["sessions"][0]["stages"][0]["summary"]["list"], nlohmann::json({1, 2}));
}

}  // namespace
}  // namespace hoikit
