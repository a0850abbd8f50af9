// The handover session's files: depth PNGs, object classes, detections, robot stream,
// ground truth and the manifest, round trips and the errors for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hoikit/io/handover/depth_png.h"
#include "hoikit/io/handover/detections_jsonl.h"
#include "hoikit/io/handover/handover_session.h"
#include "hoikit/io/handover/keypoint_network_spec_json.h"
#include "hoikit/io/handover/object_classes_csv.h"
#include "hoikit/io/handover/robot_jsonl.h"
#include "hoikit/io/handover/truth_jsonl.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;
using testing::ErrorMessage;
using testing::TempDir;
using testing::WriteText;

TEST(DepthPng, RoundTripsMillimetres) {
  TempDir dir;
  DepthImage depth(8, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) depth.at(x, y) = static_cast<std::uint16_t>(x * 1000 + y);
  depth.at(3, 2) = 0;
  WriteDepthPng(DepthFramePath(dir.path(), 12), depth);
  EXPECT_EQ(DepthFramePath(dir.path(), 12).filename(), "000012.png");
  const DepthImage back = ReadDepthPng(dir / "000012.png", 8, 6);
  EXPECT_EQ(back.millimetres, depth.millimetres);
}

TEST(DepthPng, WrongSizeTypeOrFileAreClearErrors) {
  TempDir dir;
  WriteDepthPng(dir / "d.png", DepthImage(8, 6));
  EXPECT_THAT(ErrorMessage([&] { ReadDepthPng(dir / "d.png", 640, 480); }),
              HasSubstr("d.png: size: depth is 8x6, the colour image 640x480"));
  cv::imwrite((dir / "grey.png").string(), cv::Mat(6, 8, CV_8UC1, cv::Scalar(7)));
  EXPECT_THAT(ErrorMessage([&] { ReadDepthPng(dir / "grey.png", 8, 6); }),
              HasSubstr("type: depth must be a 16-bit single-channel PNG in millimetres, "
                        "this is 8-bit with 1 channel"));
  cv::imwrite((dir / "rgb.png").string(), cv::Mat(6, 8, CV_16UC3, cv::Scalar(7, 7, 7)));
  EXPECT_THAT(ErrorMessage([&] { ReadDepthPng(dir / "rgb.png", 8, 6); }),
              HasSubstr("16-bit with 3 channels"));
  WriteText(dir / "junk.png", "not a png");
  EXPECT_THAT(ErrorMessage([&] { ReadDepthPng(dir / "junk.png", 8, 6); }),
              HasSubstr("not a readable PNG"));
  EXPECT_THAT(ErrorMessage([&] { ReadDepthPng(dir / "none.png", 8, 6); }, ErrorKind::kIo),
              HasSubstr("no such depth frame"));
}

TEST(ObjectClassesCsv, RoundTripAndErrors) {
  TempDir dir;
  WriteObjectClassesCsv(dir / "objects.csv", DefaultObjectClasses());
  EXPECT_EQ(ReadObjectClassesCsv(dir / "objects.csv"), DefaultObjectClasses());
  WriteText(dir / "bad.csv", "class,size_x_m,size_y_m,size_z_m\ncup,0.08,-0.1,0.08\n");
  EXPECT_THAT(ErrorMessage([&] { ReadObjectClassesCsv(dir / "bad.csv"); }),
              HasSubstr("bad.csv:2: size_y_m: not a positive size"));
  WriteText(dir / "twice.csv", "class,size_x_m,size_y_m,size_z_m\ncup,1,1,1\ncup,1,1,1\n");
  EXPECT_THAT(ErrorMessage([&] { ReadObjectClassesCsv(dir / "twice.csv"); }),
              HasSubstr("twice.csv:3: class: class 'cup' given twice"));
  WriteText(dir / "columns.csv", "class,size_x_m\ncup,1\n");
  EXPECT_THAT(ErrorMessage([&] { ReadObjectClassesCsv(dir / "columns.csv"); }),
              HasSubstr("size_y_m"));
}

HandoverDetections SomeDetections() {
  HandoverDetections d;
  d.frame = 7;
  d.t = 0.25;
  HandObservation h;
  h.side = HandSide::kLeft;
  h.score = 0.9;
  h.box = {10, 20, 110, 140};
  for (int k = 0; k < kNumHandKeypoints; ++k) h.keypoints[k] = {{20.0 + k, 30.0 + 2 * k}, 0.8};
  h.keypoints[4].score = 0.0;
  d.hands.push_back(h);
  ObjectDetection o;
  o.observation = {"cup", 0.75, {50, 60, 90, 120}, 4};
  std::vector<ObjectKeypoint> k(9, ObjectKeypoint{{70.0, 90.0}, 0.6});
  k[3].confidence = 0.0;
  o.keypoints = k;
  d.objects.push_back(o);
  ObjectDetection bare;
  bare.observation = {"bottle", 0.5, {0, 0, 5, 5}, -1};
  d.objects.push_back(bare);
  return d;
}

TEST(DetectionsJsonl, RoundTrip) {
  const HandoverDetections d = SomeDetections();
  const HandoverDetections back = ParseDetectionsLine(DetectionsToJson(d), "x", 1);
  EXPECT_EQ(back.frame, 7);
  EXPECT_EQ(back.t, 0.25);
  ASSERT_EQ(back.hands.size(), 1u);
  EXPECT_EQ(back.hands[0].side, HandSide::kLeft);
  EXPECT_EQ(back.hands[0].box.x1, 110);
  EXPECT_EQ(back.hands[0].keypoints[20].pixel, Eigen::Vector2d(40, 70));
  EXPECT_EQ(back.hands[0].keypoints[4].score, 0.0);
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[0].observation.class_name, "cup");
  EXPECT_EQ(back.objects[0].observation.track, 4);
  ASSERT_TRUE(back.objects[0].keypoints.has_value());
  EXPECT_EQ((*back.objects[0].keypoints)[3].confidence, 0.0);
  EXPECT_EQ((*back.objects[0].keypoints)[5].pixel, Eigen::Vector2d(70, 90));
  EXPECT_EQ(back.objects[1].observation.track, -1);
  EXPECT_FALSE(back.objects[1].keypoints.has_value());
}

TEST(DetectionsJsonl, BadLinesNameTheirLineAndFieldAndTheReaderGoesOn) {
  TempDir dir;
  const std::string good = DetectionsToJson(SomeDetections());
  std::string text = good + "\n{not json\n";
  text += R"({"frame": 8, "t": 0.3, "hands": [], "objects": [{"class": "cup", "score": 0.5, "box": [9, 0, 5, 5]}]})" "\n";
  text += R"({"frame": 9, "t": 0.3, "hands": [], "objects": [{"class": "cup", "score": 1.5, "box": [0, 0, 5, 5]}]})" "\n";
  text += R"({"frame": 10, "t": 0.3, "hands": [], "objects": [{"class": "cup", "score": 0.5, "box": [0, 0, 5, 5], "keypoints": [[1, 2, 0.5]]}]})" "\n";
  text += "\n" + good + "\n";
  WriteText(dir / "d.jsonl", text);
  DetectionsReader reader((dir / "d.jsonl").string());
  EXPECT_TRUE(reader.Next().has_value());
  EXPECT_THAT(ErrorMessage([&] { reader.Next(); }), HasSubstr("d.jsonl:2: not a JSON object"));
  EXPECT_THAT(ErrorMessage([&] { reader.Next(); }),
              HasSubstr("d.jsonl:3: objects[0].box: corners out of order"));
  EXPECT_THAT(ErrorMessage([&] { reader.Next(); }),
              HasSubstr("d.jsonl:4: objects[0].score: outside [0, 1]"));
  EXPECT_THAT(ErrorMessage([&] { reader.Next(); }),
              HasSubstr("d.jsonl:5: objects[0].keypoints: must be an array of 9"));
  EXPECT_TRUE(reader.Next().has_value());
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_THAT(ErrorMessage([&] { DetectionsReader r((dir / "no.jsonl").string()); },
                           ErrorKind::kIo),
              HasSubstr("cannot open the detections"));
}

TEST(RobotJsonl, MalformedLinesAreSkippedAndListed) {
  TempDir dir;
  RobotSample a{3, 0.1, Eigen::Vector3d(0.1, 0.2, 0.5), false}, b{4, 0.13, std::nullopt, true};
  WriteText(dir / "r.jsonl", RobotSampleToJson(a) + "\n" +
                                 R"({"frame": 5, "t": 0.2, "contact": "yes"})" "\n" +
                                 RobotSampleToJson(b) + "\n");
  const RobotStream s = ReadRobotJsonl(dir / "r.jsonl");
  ASSERT_EQ(s.by_frame.size(), 2u);
  EXPECT_EQ(*s.by_frame.at(3).gripper_in_cam, Eigen::Vector3d(0.1, 0.2, 0.5));
  EXPECT_FALSE(s.by_frame.at(4).gripper_in_cam.has_value());
  EXPECT_TRUE(*s.by_frame.at(4).contact);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_EQ(s.skipped[0].line, 2);
  EXPECT_THAT(s.skipped[0].message, HasSubstr("contact: must be true, false or null"));
}

TEST(TruthJsonl, RoundTrip) {
  TempDir dir;
  HandoverTruth t;
  t.frame = 2;
  t.t = 0.066;
  t.state = HandoverState::kOffer;
  t.gate = GateDecision::kHandObject;
  t.target = 1;
  t.hand_visible = true;
  t.palm_in_cam = Eigen::Vector3d(0.01, 0.02, 0.5);
  t.hand_object_distance_m = 0.07;
  t.objects.push_back({1, "cup", {1, 2, 3, 4}, true,
                       Rigid3d(Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5), Eigen::Vector3d(0, 0, 1))});
  WriteTruthJsonl(dir / "t.jsonl", {t, t});
  const std::vector<HandoverTruth> back = ReadTruthJsonl(dir / "t.jsonl");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].state, HandoverState::kOffer);
  EXPECT_EQ(back[1].gate, GateDecision::kHandObject);
  EXPECT_EQ(back[1].target, 1);
  EXPECT_EQ(back[1].objects[0].class_name, "cup");
  EXPECT_NEAR(RotationDistance(back[1].objects[0].cam_from_object, t.objects[0].cam_from_object),
              0.0, 1e-12);
  WriteText(dir / "bad.jsonl", R"({"frame": 1, "t": 0, "state": "holding"})" "\n");
  EXPECT_THAT(ErrorMessage([&] { ReadTruthJsonl(dir / "bad.jsonl"); }),
              HasSubstr("bad.jsonl:1: state: not a handover state"));
}

TEST(HandoverSession, RoundTripAndErrors) {
  TempDir dir;
  HandoverSessionFiles f;
  f.seed = 5;
  f.sequences.push_back({"seq000", 90, "detections/seq000.jsonl", "depth/seq000", "", ""});
  WriteHandoverSession(dir.path(), f);
  const HandoverSessionFiles back = ReadHandoverSession(dir.path());
  EXPECT_EQ(back.seed, 5u);
  ASSERT_EQ(back.sequences.size(), 1u);
  EXPECT_EQ(back.sequences[0].depth, "depth/seq000");
  EXPECT_EQ(back.sequences[0].robot, "");
  EXPECT_EQ(back.zone.max_m, f.zone.max_m);
  WriteText(dir / "handover.json", R"({"format": "hoikit-handover", "version": 2})");
  EXPECT_THAT(ErrorMessage([&] { ReadHandoverSession(dir.path()); }),
              HasSubstr("version: unsupported version"));
  TempDir empty("handover_session_empty");
  EXPECT_THAT(ErrorMessage([&] { ReadHandoverSession(empty.path()); }, ErrorKind::kBadInput),
              HasSubstr("not a handover session"));
}

TEST(KeypointNetworkSpec, ReadsTheSpecAndNamesTheBadKey) {
  testing::TempDir dir;
  const auto path = dir / "spec.json";
  testing::WriteText(path, R"({"input": {"width": 256, "height": 192, "channels": "bgr",
      "mean": [123.7, 116.3, 103.5], "std": [58.4, 57.1, 57.4]},
    "output": {"name": "kp", "keypoints": 9, "coordinates": "pixels"}})");
  const KeypointNetworkSpec spec = ReadKeypointNetworkSpec(path);
  EXPECT_EQ(spec.width, 256);
  EXPECT_EQ(spec.height, 192);
  EXPECT_TRUE(spec.bgr);
  EXPECT_DOUBLE_EQ(spec.mean[2], 103.5);
  EXPECT_DOUBLE_EQ(spec.std[0], 58.4);
  EXPECT_EQ(spec.output, "kp");
  EXPECT_EQ(spec.keypoints, 9);
  EXPECT_TRUE(spec.confidences);
  EXPECT_FALSE(spec.normalised);
  const auto field_of = [&](const std::string& text) {
    testing::WriteText(path, text);
    try {
      ReadKeypointNetworkSpec(path);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      return e.where().field;
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of(R"({"input": {"width": 8}, "output": {"keypoints": 9}})"), "input.height");
  EXPECT_EQ(field_of(R"({"input": {"width": 8, "height": 8}, "output": {"keypoints": 0}})"),
            "output.keypoints");
  EXPECT_EQ(field_of(R"({"input": {"width": 8, "height": 8, "std": [1, 0, 1]},
                         "output": {"keypoints": 9}})"),
            "input.std[1]");
  EXPECT_EQ(field_of(R"({"input": {"width": 8, "height": 8, "chanels": "rgb"},
                         "output": {"keypoints": 9}})"),
            "input.chanels");
  EXPECT_EQ(field_of(R"({"input": {"width": 8, "height": 8},
                         "output": {"keypoints": 9, "coordinates": "cm"}})"),
            "output.coordinates");
}

}  // namespace
}  // namespace hoikit
