// The report's multi-view hands and ranging sections against summaries computed
// independently: the MPJPE per keypoint and the cameras' validity from the raw JSON
// lines and the truth files, the fit's MPJPE / MPVPE from `hands fit`'s own summary,
// the ranging tables from `range eval`'s evaluation; a corrupt hands file is a named
// problem and the rest of the page is written.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/hands/multiview_truth.h"
#include "hoikit/pipeline/hands_fit_stage.h"
#include "hoikit/pipeline/range_eval_stage.h"
#include "hoikit/pipeline/simulate_hands_mono_stage.h"
#include "hoikit/pipeline/simulate_hands_multiview_stage.h"
#include "hoikit/report/html_report.h"
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_test_rows.h"
#include "hoikit/report/html_text.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string Row(const std::string& html, const std::string& id,
                const std::string& first) {
  return testing::HtmlTableRow(html, id, first);
}

std::vector<json> JsonLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<json> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(json::parse(line));
  return lines;
}

// A small simulated hands session (box rig, 8 frames), triangulated and fitted with
// meshes, shared by the tests (built once).
class HtmlReportHandsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir("html_hands");
    HandsMultiviewSessionOptions simulate;
    simulate.world.rig = RigKind::kBox;
    simulate.world.num_frames = 8;
    WriteHandsMultiviewSession(Session(), simulate);
    HandsFitOptions fit;
    fit.meshes = true;
    fit_ = new HandsFitSummary(FitHandSession(Session(), fit));
    HandsTriangulateOptions triangulate;
    TriangulateHandSession(Session(), triangulate);
  }
  static void TearDownTestSuite() {
    delete fit_;
    delete dir_;
  }
  static fs::path Session() { return dir_->path() / "hands"; }
  static testing::TempDir* dir_;
  static HandsFitSummary* fit_;
};
testing::TempDir* HtmlReportHandsTest::dir_ = nullptr;
HandsFitSummary* HtmlReportHandsTest::fit_ = nullptr;

TEST_F(HtmlReportHandsTest, MpjpePerKeypointIsTheRawFilesAgainstTheTruth) {
  const MultiviewTruth truth = ReadMultiviewTruth(Session());
  const int first = truth.cameras.at(truth.camera_names.front()).first_true_frame;
  std::array<double, kNumHandKeypoints> sum_mm{};
  std::array<int, kNumHandKeypoints> count{};
  for (const json& line : JsonLines(Session() / "hands" / "keypoints3d.jsonl")) {
    const std::size_t k = line["frame"].get<std::int64_t>() + first;
    if (k >= truth.points.size()) continue;
    for (const json& hand : line["hands"]) {
      const int side = hand["side"] == "left" ? 0 : 1;
      for (int i = 0; i < kNumHandKeypoints; ++i) {
        const json& p = hand["keypoints"][i];
        if (p.is_null()) continue;
        const Eigen::Vector3d x(p[0].get<double>(), p[1].get<double>(),
                                p[2].get<double>());
        sum_mm[i] += 1000.0 * (x - truth.points[k][side][i]).norm();
        ++count[i];
      }
    }
  }
  const SessionReportData data = LoadSessionReportData(Session());
  ASSERT_TRUE(data.hands.keypoints3d) << data.hands.keypoints3d.absent;
  const HandKeypointErrors errors =
      ComputeHandKeypointErrors(*data.hands.keypoints3d, *data.hands.truth);
  const std::string html = HandsSection(data);
  int total = 0;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    ASSERT_GT(count[i], 0) << i;
    total += count[i];
    EXPECT_EQ(errors.points[i], count[i]) << i;
    EXPECT_NEAR(errors.mpjpe_mm[i], sum_mm[i] / count[i], 1e-9) << i;
    EXPECT_NE(Row(html, "hands-mpjpe", std::to_string(i))
                  .find("<td>" + HtmlNumber(sum_mm[i] / count[i]) + "</td>"),
              std::string::npos)
        << i;
  }
  EXPECT_EQ(errors.total_points, total);
  // A robust triangulation of a 2 px detector: millimetres, not centimetres.
  EXPECT_LT(errors.mpjpe_mm_all, 20.0);
}

TEST_F(HtmlReportHandsTest, CameraValidityIsTheRawFlags) {
  std::map<std::string, std::pair<long, long>> views_and_kept;  // per camera
  for (const json& line : JsonLines(Session() / "hands" / "keypoints3d.jsonl")) {
    for (const json& hand : line["hands"]) {
      for (const auto& [camera, flags] : hand["valid"].items()) {
        ++views_and_kept[camera].first;
        for (const json& f : flags) views_and_kept[camera].second += f.get<int>();
      }
    }
  }
  const SessionReportData data = LoadSessionReportData(Session());
  const std::string html = HandsSection(data);
  ASSERT_EQ(views_and_kept.size(), 4u);
  for (const auto& [camera, counts] : views_and_kept) {
    const double kept = 100.0 * counts.second / (21.0 * counts.first);
    EXPECT_NE(
        Row(html, "hands-validity", camera).find("<td>" + HtmlNumber(kept, 1) + "</td>"),
        std::string::npos)
        << camera << ": " << Row(html, "hands-validity", camera);
  }
  EXPECT_NE(html.find("data-chart=\"hands-validity\" data-marks=\"4\""),
            std::string::npos);
  EXPECT_NE(html.find("data-chart=\"hands-mpjpe\" data-marks=\"21\""), std::string::npos);
}

TEST_F(HtmlReportHandsTest, FitFiguresAreTheFitStagesEvaluation) {
  ASSERT_TRUE(fit_->evaluation.has_value());
  ASSERT_TRUE(fit_->evaluation->has_mesh);
  const SessionReportData data = LoadSessionReportData(Session());
  ASSERT_TRUE(data.hands.fit_evaluation) << data.hands.fit_evaluation.absent;
  const HandFitEvaluation& e = *fit_->evaluation;
  const std::string row = Row(HandsSection(data), "hands-fit", std::to_string(e.frames));
  for (const double mm : {e.mpjpe_mm, e.pa_mpjpe_mm, e.mpvpe_mm, e.pa_mpvpe_mm})
    EXPECT_NE(row.find("<td>" + HtmlNumber(mm) + "</td>"), std::string::npos)
        << mm << row;
}

TEST_F(HtmlReportHandsTest, SceneHasTheRigsCamerasTheBonesAndTheMeshes) {
  const SessionReportData data = LoadSessionReportData(Session());
  const json scene = SceneJson(data);
  EXPECT_EQ(scene["cameras"].size(), 4u);
  EXPECT_EQ(scene["hands"]["bones"].size(), 20u);
  ASSERT_FALSE(scene["steps"].empty());
  ASSERT_GT(fit_->meshes_written, 0);
  EXPECT_EQ(static_cast<int>(data.hands.meshes.size()) * 2, fit_->meshes_written);
  const std::string first = std::to_string(scene["steps"][0].get<std::int64_t>());
  EXPECT_TRUE(scene["hands"]["frames"].contains(first));
  // Every mesh's vertices index the faces of its side.
  for (const auto& [frame, meshes] : scene["hands"]["meshes"].items()) {
    for (const json& mesh : meshes) {
      const json& faces = scene["hands"]["mesh_faces"][mesh["side"].get<std::string>()];
      ASSERT_FALSE(faces.empty());
      int top = 0;
      for (const json& f : faces) top = std::max(top, f.get<int>());
      EXPECT_EQ(mesh["vertices"].size(), 3u * (top + 1)) << frame;
    }
  }
}

TEST_F(HtmlReportHandsTest, CorruptHandsFileIsNamedAndTheRestIsWritten) {
  testing::TempDir copy;
  fs::copy(Session(), copy.path(), fs::copy_options::recursive);
  const fs::path broken = copy.path() / "hands" / "keypoints3d.jsonl";
  std::ofstream(broken) << "{\"frame\": 1, \"t\": 0.1, \"hands\": [{\"side\": \"middle\"";
  const SessionReportData data = LoadSessionReportData(copy.path());
  ASSERT_EQ(data.problems.size(), 1u);
  EXPECT_NE(data.problems[0].find(broken.string()), std::string::npos)
      << data.problems[0];
  EXPECT_FALSE(data.hands.keypoints3d);
  ASSERT_TRUE(data.hands.fit_evaluation);  // the fit is still measured
  const std::string page = SessionReportHtml(data);
  EXPECT_NE(page.find("Files that could not be read"), std::string::npos);
  EXPECT_NE(page.find("id=\"hands\" class=\"present\""), std::string::npos);
  EXPECT_NE(page.find("data-table=\"hands-fit\""), std::string::npos);
}

TEST(HtmlReportRanging, TablesAreRangeEvalsEvaluation) {
  testing::TempDir dir;
  HandsMonoSessionOptions options;
  options.world.subjects = 2;
  options.world.frames_per_sequence = 3;
  options.world.distances_cm = {30, 60, 90};
  WriteHandsMonoSession(dir.path(), options);
  const RangeEvalSummary eval = EvaluateRangingSession(dir.path());
  const SessionReportData data = LoadSessionReportData(dir.path());
  ASSERT_TRUE(data.ranging) << data.ranging.absent;
  const std::string html = RangingSection(data);
  for (const char* model : {"model1", "model2", "model3", "model4", "hoikit", "limit"}) {
    const ModelErrors* e = eval.evaluation.table.Find(model);
    ASSERT_NE(e, nullptr) << model;
    const std::string row = Row(html, "ranging-mre", model);
    EXPECT_NE(row.find("<td>" + HtmlNumber(100.0 * e->all.Mre(), 2) + "</td>"),
              std::string::npos)
        << model << row;
    // Its Table 2-4 equivalent: the row of 60 cm holds that distance's MRE.
    EXPECT_NE(
        Row(html, std::string("ranging-") + model, "60")
            .find("<td>" + HtmlNumber(100.0 * e->by_distance.at(60).Mre(), 2) + "</td>"),
        std::string::npos)
        << model;
  }
  // One line per model over the three distances.
  EXPECT_NE(html.find("data-chart=\"ranging-mre-distance\" data-marks=\"18\""),
            std::string::npos);
}

}  // namespace
}  // namespace hoikit
