// The HTML report's section builders against the summaries they show, the loader on
// sessions with parts missing or unreadable, and the page's scene data.
#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/core/error.h"
#include "hoikit/io/session/session.h"
#include "hoikit/report/html_report.h"
#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_svg.h"
#include "hoikit/report/html_test_rows.h"
#include "hoikit/report/html_text.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

bool Has(const std::string& html, const std::string& text) {
  return html.find(text) != std::string::npos;
}

std::string Row(const std::string& html, const std::string& id, const std::string& first) {
  return testing::HtmlTableRow(html, id, first);
}

SessionSpec TwoCameraSpec() {
  SessionSpec spec;
  spec.cameras = {"left", "right"};
  spec.image_width = 640;
  spec.image_height = 480;
  spec.marker_side_m = 0.05;
  spec.num_steps = 2;
  spec.fingertips = {"thumb"};
  return spec;
}

// Two cameras with calibration and locate figures, a track summary; no truth.
class HtmlSectionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_.root = "session";
    data_.spec.value = TwoCameraSpec();
    RigFile rig;
    for (int i = 0; i < 2; ++i) {
      const std::string name = i == 0 ? "left" : "right";
      Intrinsics in;
      in.camera = Camera::Pinhole(CameraModel::kOpenCV, 640, 480, 500 + i, 501, 320, 240);
      CalibrationStats stats;
      stats.views_used = 10 + i;
      stats.views_rejected = i;
      stats.reprojection.count = 540;
      stats.reprojection.rms_px = 0.1234 + i;
      stats.reprojection.mean_px = 0.0987;
      stats.coverage = 0.625;
      for (int v = 0; v < 3; ++v) stats.views.push_back({"00" + std::to_string(v), true,
                                                         0.1 * (v + 1), 54, ""});
      in.stats = stats;
      data_.intrinsics[name].value = in;
      data_.corners[name].calib_detected = {{10, 10}, {630, 470}, {320, 240}};
      data_.corners[name].marker_error_px = {{0.1, 0.0}, {-0.1, 0.05}, {0.0, -0.1}};
      RigCamera cam{name, in.camera, Rigid3d(Eigen::Quaterniond::Identity(),
                                             Eigen::Vector3d(0.1 * i, 0.0, 0.5))};
      rig.rig.cameras.push_back(cam);
      ReprojectionStats locate;
      locate.num_markers = 7 + i;
      locate.count = 28;
      locate.mean_px = 0.0456 + i;
      rig.locate[name] = locate;
    }
    data_.rig.value = rig;
    TrackSummaryFigures track;
    BodyErrorTable object;
    object.body = "object";
    ErrorTableRow row;
    row.camera = "left";
    row.num_markers = 5;
    row.stats.count = 20;
    row.stats.mean_px = 0.4321;
    object.rows = {row};
    row.camera = "overall";
    row.stats.mean_px = 0.3333;
    object.rows.push_back(row);
    object.direction.count = 20;
    object.direction.sigma_major_px = 0.3;
    object.direction.sigma_minor_px = 0.2;
    track.tables = {object};
    data_.track_summary.value = track;
  }
  SessionReportData data_;
};

TEST_F(HtmlSectionsTest, Table61HoldsEachCamerasCalibrationFigures) {
  const std::string html = CalibrationSection(data_);
  const std::string left = Row(html, "table-6-1", "left");
  const std::string right = Row(html, "table-6-1", "right");
  EXPECT_TRUE(Has(left, "<td>10</td><td>0</td><td>540</td><td>0.099</td>")) << left;
  EXPECT_TRUE(Has(left, "<td>0.123</td>")) << left;   // RMS
  EXPECT_TRUE(Has(left, "<td>62.5</td>")) << left;    // coverage %
  EXPECT_TRUE(Has(left, "<td>500.00</td>")) << left;  // fx
  EXPECT_TRUE(Has(right, "<td>11</td><td>1</td>")) << right;
  EXPECT_TRUE(Has(right, "<td>1.123</td>")) << right;
  EXPECT_TRUE(Has(right, "<td>501.00</td><td>501.00</td>")) << right;
  // A coverage map per camera with 16 x 9 cells, one per-view histogram and box plot.
  EXPECT_TRUE(Has(html, "data-chart=\"coverage-left\" data-marks=\"144\""));
  EXPECT_TRUE(Has(html, "data-chart=\"coverage-right\" data-marks=\"144\""));
  EXPECT_TRUE(Has(html, "data-chart=\"calib-view-rms-box\" data-marks=\"2\""));
  // No truth: the detector's errors are absent, named.
  EXPECT_TRUE(Has(html, "class=\"absent\">Absent: detected corners against the truth"));
}

TEST_F(HtmlSectionsTest, Table62HoldsEachCamerasLocateFiguresAndCentre) {
  const std::string html = CameraPosesSection(data_);
  const std::string right = Row(html, "table-6-2", "right");
  EXPECT_TRUE(Has(right, "<td>8</td><td>28</td><td>1.046</td>")) << right;
  // centre = -R^T t = (-100, 0, -500) mm
  EXPECT_TRUE(Has(right, "<td>-100.0</td><td>0.0</td><td>-500.0</td>")) << right;
  EXPECT_TRUE(Has(html, "data-chart=\"marker-detect-error\" data-marks=\"2\""));
}

// The left camera's file has the intrinsics' covariance (cx, cy: 1σ 2 px and 1 px, no
// other term), the right one's not: the left map is 2 px in every cell (largest axis).
TEST_F(HtmlSectionsTest, ProjectionSigmaIsDrawnWhereTheCovarianceExists) {
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(9, 9);
  covariance(2, 2) = 4.0;
  covariance(3, 3) = 1.0;
  data_.intrinsics["left"].value->params_covariance = covariance;
  const std::string html = CalibrationSection(data_);
  // 640 x 480: 32 x 24 cells, every one a mark, the largest 2 px.
  EXPECT_TRUE(Has(html, "data-chart=\"projection-sigma-left\" data-marks=\"768\" "
                        "data-max=\"2.000\""));
  EXPECT_TRUE(Has(html, "semi-major axis"));  // the page says what is drawn
  EXPECT_FALSE(Has(html, "data-chart=\"projection-sigma-right\""));
  EXPECT_TRUE(Has(html, "Absent: right: the intrinsics&#39; covariance is absent"));
}

TEST_F(HtmlSectionsTest, Table62PerMarkerFromTheLocateFile) {
  std::string html = CameraPosesSection(data_);
  EXPECT_TRUE(Has(html, "Absent: residuals per marker: "));
  data_.marker_residuals.value = std::vector<MarkerResidualsRow>{
      {"left", {3, 5, 0, 0.25, 0.5}},
      {"left", {4, 0, 2, 0.0, 0.0}},  // only rejected: in the table, not the charts
      {"right", {3, 4, 1, 0.75, 1.25}}};
  html = CameraPosesSection(data_);
  EXPECT_TRUE(Has(Row(html, "table-6-2-markers", "right"),
                  "<td>3</td><td>4</td><td>1</td><td>0.750</td><td>1.250</td>"));
  EXPECT_TRUE(Has(html, "data-chart=\"marker-rms-left\" data-marks=\"1\""));
  EXPECT_TRUE(Has(html, "data-chart=\"marker-rms-right\" data-marks=\"1\""));
  EXPECT_TRUE(Has(html, "data-chart=\"marker-rms-box\" data-marks=\"2\""));
  EXPECT_TRUE(Has(html, "(3 rows)"));
}

TEST_F(HtmlSectionsTest, TrackingTablesAndEllipses) {
  const std::string html = TrackingSection(data_);
  EXPECT_TRUE(Has(Row(html, "table-6-3", "left"), "<td>5</td><td>20</td><td>0.432</td>"));
  EXPECT_TRUE(Has(Row(html, "table-6-3", "overall"), "<td>0.333</td>"));
  EXPECT_TRUE(Has(html, "data-chart=\"track-error-ellipses\" data-marks=\"1\""));
  // Three errors per camera, two cameras: 6 points and 2 ellipses.
  EXPECT_TRUE(Has(html, "data-chart=\"marker-error-scatter\" data-marks=\"8\""));
}

TEST_F(HtmlSectionsTest, SceneHasEveryCameraAtItsCentre) {
  const nlohmann::json scene = SceneJson(data_);
  ASSERT_EQ(scene["cameras"].size(), 2u);
  EXPECT_EQ(scene["cameras"][1]["name"], "right");
  // box_from_cam's translation is the centre (-0.1, 0, -0.5).
  EXPECT_DOUBLE_EQ(scene["cameras"][1]["box_from_cam"][3].get<double>(), -0.1);
  EXPECT_DOUBLE_EQ(scene["cameras"][1]["box_from_cam"][11].get<double>(), -0.5);
  EXPECT_EQ(scene["steps"].size(), 2u);
}

// With a comparison (a synthetic session): the truth's columns and the per-step errors.
TEST_F(HtmlSectionsTest, GroundTruthColumnsAreTheComparisonsFigures) {
  CompareSummary compare;
  CameraComparison& left = compare.cameras.emplace_back();
  left.name = "left";
  left.has_intrinsics = left.has_pose = true;
  left.intrinsics.fx_rel_err = 0.000123;
  left.intrinsics.cx_err_px = 0.456;
  left.pose.rot_err_deg = 0.0321;
  left.pose.trans_err_mm = 0.789;
  left.calib_detect_rms_px = 0.0654;
  compare.tracking.has_results = true;
  compare.tracking.object.steps_tracked = 2;
  compare.tracking.object.rot_err_deg_max = 0.1234;
  compare.tracking.object.trans_err_mm_rms = 0.0456;
  compare.tracking.object.steps = {{0, 3, 0.1, 0.02, 0.05, 0.01}, {1, 3, 0.12, 0.03, 0.05, 0.01}};
  data_.comparison.value = compare;
  const std::string calib = Row(CalibrationSection(data_), "table-6-1", "left");
  EXPECT_TRUE(Has(calib, "<td>0.000123</td><td>0.456</td>")) << calib;
  EXPECT_TRUE(Has(calib, "<td>0.065</td>")) << calib;
  const std::string pose = Row(CameraPosesSection(data_), "table-6-2", "left");
  EXPECT_TRUE(Has(pose, "<td>0.0321</td><td>0.789</td>")) << pose;
  const std::string tracking = TrackingSection(data_);
  const std::string object = Row(tracking, "track-truth", "object");
  EXPECT_TRUE(Has(object, "<td>2</td>")) << object;
  EXPECT_TRUE(Has(object, "<td>0.1234</td>")) << object;
  EXPECT_TRUE(Has(object, "<td>0.046</td>")) << object;
  // Two steps of the object, rotation and translation, with their 1-sigma bands.
  EXPECT_TRUE(Has(tracking, "data-chart=\"track-rot-error\" data-marks=\"2\""));
  EXPECT_TRUE(Has(tracking, "data-chart=\"track-trans-error\" data-marks=\"2\""));
  EXPECT_TRUE(Has(tracking, "class=\"band\""));
}

TEST(HtmlReport, EmptySessionGivesEverySectionAbsent) {
  SessionReportData data;
  data.root = "nothing";
  data.spec.absent = "nothing/session.yaml not found";
  data.rig.absent = "nothing/results/rig.yaml not found";
  data.track_summary.absent = "nothing/results/track_summary.json not found";
  const std::string page = SessionReportHtml(data);
  int absent = 0;
  for (std::size_t at = page.find("class=\"absent\" data-absent"); at != std::string::npos;
       at = page.find("class=\"absent\" data-absent", at + 1))
    ++absent;
  EXPECT_EQ(absent, 7);  // all but the overview
  EXPECT_TRUE(Has(page, "data-absent=\"nothing/results/rig.yaml not found\""));
  EXPECT_TRUE(Has(page, "data-absent=\"nothing/results/track_summary.json not found\""));
  EXPECT_TRUE(Has(page, "id=\"selfcheck\" data-status=\"pending\""));
}

TEST(HtmlLoader, PartialSessionIsAbsentPartsAndCorruptFileIsAProblem) {
  const testing::TempDir temp;
  const SessionLayout layout(temp.path());
  WriteSessionSpec(layout.SessionYaml(), TwoCameraSpec());
  fs::create_directories(layout.Results().dir);
  std::ofstream(layout.Results().Rig()) << "%YAML:1.0\n---\nrig_frame: [ not closed\n";
  const SessionReportData data = LoadSessionReportData(temp.path());
  ASSERT_TRUE(data.spec);
  EXPECT_FALSE(data.rig);
  EXPECT_FALSE(data.track_summary);
  EXPECT_TRUE(Has(data.track_summary.absent, "track_summary.json not found"));
  ASSERT_EQ(data.problems.size(), 1u);
  EXPECT_TRUE(Has(data.problems[0], layout.Results().Rig().string())) << data.problems[0];
  const std::string page = SessionReportHtml(data);
  EXPECT_TRUE(Has(page, "Files that could not be read"));
  EXPECT_TRUE(Has(page, HtmlEscape(layout.Results().Rig().string())));
}

TEST(HtmlLoader, NotAFolderIsBadInput) {
  try {
    LoadSessionReportData("/nonexistent/session");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_TRUE(Has(e.what(), "/nonexistent/session"));
  }
}

TEST(HtmlSvg, ChartsCountTheirMarks) {
  EXPECT_TRUE(Has(SvgHistogram("h", "t", {0.1, 0.2, 0.3}, 7, "px"), "data-marks=\"7\""));
  const std::string lines = SvgLineChart("l", "t", {{"a", {0, 1, 2}, {1, 2, 3}, {}}}, "x", "y");
  EXPECT_TRUE(Has(lines, "data-marks=\"3\""));
  const std::string esc = HtmlEscape("<a & \"b\">");
  EXPECT_EQ(esc, "&lt;a &amp; &quot;b&quot;&gt;");
}

}  // namespace
}  // namespace hoikit
