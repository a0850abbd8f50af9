// Each stage summary's BriefReport() on a small hand-made summary, and the stages'
// Options::Check() on their defaults and on what they refuse.
#include <gtest/gtest.h>

#include "hoikit/core/error.h"
#include "hoikit/pipeline/calibrate_images_stage.h"
#include "hoikit/pipeline/compare_stage.h"
#include "hoikit/pipeline/demo_stage.h"
#include "hoikit/pipeline/run_stage.h"

namespace hoikit {
namespace {

// Two cameras: left calibrated from 10 views (2 rejected), right failed.
CalibrateSummary TwoCameraCalibration() {
  CalibrateSummary summary;
  CameraCalibrationResult& left = summary.cameras.emplace_back();
  left.name = "left";
  left.ok = true;
  left.intrinsics.views_used = 10;
  left.intrinsics.views_rejected = 2;
  left.intrinsics.stats.rms_px = 0.25;
  CameraCalibrationResult& right = summary.cameras.emplace_back();
  right.name = "right";
  right.failure = "fewer than 5 usable views";
  summary.seconds = 1.5;
  return summary;
}

LocateSummary OneCameraLocated() {
  LocateSummary summary;
  CameraLocateResult& left = summary.cameras.emplace_back();
  left.name = "left";
  left.ok = true;
  left.extrinsics.num_markers = 40;
  left.extrinsics.stats.mean_px = 0.125;
  summary.output = "s/results/rig.yaml";
  summary.marker_residuals = "s/results/marker_residuals.csv";
  summary.seconds = 2.0;
  summary.detect_s = 1.5;
  summary.solve_s = 0.5;
  return summary;
}

// Three steps: the object posed at steps 0 and 2 (step 2 by one camera only), the
// thumb at every step; one image missing.
TrackStageSummary ThreeStepTrack() {
  TrackStageSummary summary;
  summary.fingers = {"thumb"};
  summary.steps_total = 3;
  summary.detections = 120;
  summary.whole_image_searches = 2;
  summary.missing_images = {"s/capture/step_001/left.png"};
  for (int step = 0; step < 3; ++step) {
    StepTrack& s = summary.result.steps.emplace_back();
    s.step = step;
    s.object.ok = step != 1;
    s.object.num_cameras = step == 2 ? 1 : 2;
    s.fingers.emplace_back().ok = true;
  }
  BodyErrorTable& object = summary.tables.emplace_back();
  object.body = "object";
  object.rows.emplace_back().stats.rms_px = 0.5;
  summary.seconds = 3.0;
  summary.detect_s = 2.0;
  summary.solve_s = 0.75;
  summary.write_s = 0.25;
  return summary;
}

TEST(BriefReport, Calibrate) {
  EXPECT_EQ(TwoCameraCalibration().BriefReport(),
            "Calibrate: 1 of 2 cameras calibrated from 10 views (2 rejected), "
            "reprojection RMS 0.250 px; failed: right (fewer than 5 usable views); "
            "1.50 s.");
}

TEST(BriefReport, Locate) {
  EXPECT_EQ(OneCameraLocated().BriefReport(),
            "Locate: 1 of 1 cameras located from 40 markers, mean reprojection error "
            "0.125 px; wrote s/results/rig.yaml and s/results/marker_residuals.csv; "
            "2.00 s (detection 1.50 s, solve 0.50 s).");
}

TEST(BriefReport, Track) {
  const TrackStageSummary summary = ThreeStepTrack();
  EXPECT_EQ(summary.NumStepsWithoutObjectPose(), 1);
  EXPECT_EQ(summary.BriefReport(),
            "Track: the object posed at 2 of 3 steps (1 single-view), thumb at 3; "
            "120 markers detected (2 images searched whole), 1 image missing; object "
            "reprojection RMS 0.500 px; "
            "3.00 s (detection 2.00 s, solve 0.75 s, write 0.25 s).");
}

TEST(BriefReport, RunCountsTheStepsWithoutAnObjectPose) {
  RunSummary summary;
  summary.calibrate = TwoCameraCalibration();
  summary.locate = OneCameraLocated();
  summary.seconds = 4.0;
  EXPECT_FALSE(summary.Tracked());
  EXPECT_EQ(summary.NumFailed(), 1);  // right
  EXPECT_NE(summary.BriefReport().find("Track: not run"), std::string::npos);
  summary.track = ThreeStepTrack();
  EXPECT_EQ(summary.NumFailed(), 2);  // right, step 1
  EXPECT_EQ(summary.BriefReport(), summary.calibrate.BriefReport() + " " +
                                       summary.locate.BriefReport() + " " +
                                       summary.track.BriefReport() + " Run: 4.00 s.");
}

TEST(BriefReport, Compare) {
  CompareSummary summary;
  CameraComparison& left = summary.cameras.emplace_back();
  left.name = "left";
  left.has_intrinsics = true;
  left.intrinsics.fx_rel_err = 2e-4;
  left.intrinsics.fy_rel_err = -3e-4;
  left.intrinsics.cx_err_px = 0.5;
  left.intrinsics.cy_err_px = -0.75;
  left.has_pose = true;
  left.pose.rot_err_deg = 0.0125;
  left.pose.trans_err_mm = 0.25;
  summary.cameras.emplace_back().name = "right";  // nothing to compare
  summary.reference = "left";
  EXPECT_EQ(summary.BriefReport(),
            "Compare: 2 cameras against the ground truth (1 with intrinsics, 1 with a "
            "pose, relative to camera left); largest errors: focal length 3.0e-04 "
            "(relative), principal point 0.750 px, rotation 0.0125 deg, translation "
            "0.250 mm.");
  summary.tracking.has_results = true;
  summary.tracking.object.steps_tracked = 3;
  summary.tracking.object.steps_total = 3;
  summary.tracking.object.rot_err_deg_max = 0.5;
  summary.tracking.object.trans_err_mm_max = 1.25;
  summary.tracking.fingertips["thumb"].trans_err_mm_max = 2.5;
  summary.tracking.fingertips["thumb"].rot_err_deg_max = 1.0;
  const std::string report = summary.BriefReport();
  EXPECT_NE(report.find(" Tracking: the object at 3 of 3 steps, at most 0.500 deg and "
                        "1.250 mm off; the fingertips at most 1.000 deg and 2.500 mm."),
            std::string::npos)
      << report;
}

TEST(BriefReport, BoardRigAndImageFolders) {
  CalibrateImagesSummary summary;
  summary.calibration = TwoCameraCalibration();
  summary.has_board_rig = true;
  summary.board_rig.failure = "fewer than two cameras calibrated";
  summary.intrinsics_written = {{"left", "out/rig_left.yaml"}};
  EXPECT_FALSE(summary.Complete());
  EXPECT_EQ(summary.BriefReport(),
            summary.calibration.BriefReport() +
                " Shared-board rig: none (fewer than two cameras calibrated). Wrote the "
                "intrinsics of left to out/rig_left.yaml.");
  BoardRigStageResult rig;
  rig.ok = true;
  rig.moments_matched_by = MomentMatch::kNumberInName;
  rig.rig.num_moments = 12;
  rig.rig.stats.rms_px = 0.5;
  for (const char* name : {"cam0", "cam1", "cam2"}) {
    BoardRigCameraResult& c = rig.rig.cameras.emplace_back();
    c.name = name;
    c.connected = name != std::string("cam2");
  }
  rig.rig.unconnected = {"cam2"};
  EXPECT_EQ(rig.BriefReport(),
            "Shared-board rig: 2 of 3 cameras posed relative to cam0 from 12 board "
            "poses, reprojection RMS 0.500 px, views paired by number in the file "
            "name; left out: cam2.");
}

TEST(BriefReport, Demo) {
  DemoSummary summary;
  summary.simulation.seconds_total = 5.0;
  EXPECT_EQ(summary.BriefReport(), "Demo: simulated in 5.00 s. " +
                                       summary.stages.BriefReport() + " " +
                                       summary.compare.BriefReport());
  EXPECT_EQ(summary.Timing().at("simulate"), 5.0);
  EXPECT_EQ(summary.Timing().size(), 5u);
}

TEST(StageOptions, DefaultsPassTheirChecks) {
  EXPECT_NO_THROW(RunOptions().Check());
  EXPECT_NO_THROW(CalibrateImagesOptions().Check());
  CompareOptions compare;
  compare.session = "s";
  EXPECT_NO_THROW(compare.Check());
}

TEST(StageOptions, CompareNeedsASessionOrBothRigs) {
  const auto usage = [](const CompareOptions& options) {
    try {
      options.Check();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(usage({}), "give a SESSION, or --rig EST.yaml --truth GT.yaml");
  EXPECT_EQ(usage({"", "est.yaml", ""}),
            "--rig and --truth go together, without a SESSION");
  EXPECT_EQ(usage({"s", "est.yaml", "gt.yaml"}),
            "--rig and --truth go together, without a SESSION");
  EXPECT_EQ(usage({"", "est.yaml", "gt.yaml"}), "no error");
}

}  // namespace
}  // namespace hoikit
