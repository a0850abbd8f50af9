#include "hoikit/io/hands/keypoints_jsonl.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/io/ranging/ranging_calibration_json.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

KeypointFrame Sample() {
  KeypointFrame f;
  f.frame = 12;
  f.camera = "left";
  f.t = 0.4;
  HandDetection h;
  h.side = HandSide::kLeft;
  h.score = 0.98;
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    h.keypoints[i] = {Eigen::Vector2d(100.25 + i, 200.5 + 2 * i), 0.9};
  }
  std::array<Eigen::Vector3d, kNumHandKeypoints> w;
  for (int i = 0; i < kNumHandKeypoints; ++i) w[i] = {0.001 * i, -0.002 * i, 0.1};
  h.world = w;
  f.hands.push_back(h);
  return f;
}

TEST(KeypointsJsonl, RoundTripsExactly) {
  const KeypointFrame f = Sample();
  const KeypointFrame g = ParseKeypointLine(KeypointFrameToJson(f), "x", 1);
  EXPECT_EQ(g.frame, 12);
  EXPECT_EQ(g.camera, "left");
  ASSERT_EQ(g.hands.size(), 1u);
  EXPECT_EQ(g.hands[0].side, HandSide::kLeft);
  for (int i = 0; i < kNumHandKeypoints; ++i) {
    EXPECT_EQ(g.hands[0].keypoints[i].pixel, f.hands[0].keypoints[i].pixel);
    EXPECT_EQ((*g.hands[0].world)[i], (*f.hands[0].world)[i]);
  }
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(KeypointsJsonl, RejectsBadLinesWithTheirLineNumber) {
  const std::string good = KeypointFrameToJson(Sample());
  const std::string bad[] = {
      "{not json",
      Replace(good, "100.25", "-100.25"),        // negative coordinate
      Replace(good, "100.25", "NaN"),            // not JSON at all
      Replace(good, "100.25", "1e400"),          // infinite
      Replace(good, "[100.25,200.5,0.9],", ""),  // 20 keypoints
      Replace(good, "\"side\":\"left\"", "\"side\":\"middle\""),
      Replace(good, "\"frame\":12", "\"frame\":\"12\""),
      Replace(good, "\"frame\":12", "\"frame\":12.5"),
      Replace(good, "\"frame\":12", "\"frame\":18446744073709551615"),  // > int64
      Replace(good, "{", "{\"extra\":[1,,2],"),  // malformed where nothing is read
      good + " {}",                              // text after the object
      Replace(good, "\"score\":", "\"score\":\"high\",\"was\":"),
  };
  for (const std::string& line : bad) {
    std::istringstream in(good + "\n\n" + line + "\n" + good + "\n");
    KeypointLineReader reader(in, "stream.jsonl");
    ASSERT_TRUE(reader.Next().has_value());
    try {
      reader.Next();
      ADD_FAILURE() << "accepted: " << line;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_EQ(e.where().line, 3) << e.what();
      EXPECT_EQ(e.where().file, "stream.jsonl");
    }
    // The reader continues after the bad line.
    ASSERT_TRUE(reader.Next().has_value());
    EXPECT_FALSE(reader.Next().has_value());
  }
}

TEST(KeypointsJsonl, FileReaderSkipsMalformedLinesAndKeepsTheRest) {
  const testing::TempDir dir;
  const std::filesystem::path path = dir / "keypoints.jsonl";
  const std::string good = KeypointFrameToJson(Sample());
  {
    std::ofstream out(path);
    out << good << "\n\n"
        << Replace(good, "\"side\":\"left\"", "\"side\":\"up\"") << "\nnot json\n"
        << Replace(good, "\"frame\":12", "\"frame\":13") << "\n";
  }
  const KeypointFile file = ReadKeypointsJsonl(path);
  std::filesystem::remove(path);
  ASSERT_EQ(file.frames.size(), 2u);
  EXPECT_EQ(file.frames[1].frame, 13);
  ASSERT_EQ(file.skipped.size(), 2u);
  EXPECT_EQ(file.skipped[0].line, 3);
  EXPECT_NE(file.skipped[0].message.find("side"), std::string::npos);
  EXPECT_EQ(file.skipped[1].line, 4);
  EXPECT_THROW(ReadKeypointsJsonl(path), Error);  // gone: named I/O error
}

TEST(KeypointsJsonl, TimeIsOptionalAndNullKeypointsAreNotDetected) {
  KeypointFrame f = Sample();
  bool timed = true;
  ParseKeypointLine(KeypointFrameToJson(f, /*write_time=*/false), "x", 1, &timed);
  EXPECT_FALSE(timed);
  const KeypointFrame g = ParseKeypointLine(KeypointFrameToJson(f), "x", 1, &timed);
  EXPECT_TRUE(timed);
  EXPECT_DOUBLE_EQ(g.t, 0.4);
  const std::string with_null = Replace(KeypointFrameToJson(f), "[100.25,200.5,0.9]", "null");
  const KeypointFrame h = ParseKeypointLine(with_null, "x", 1);
  EXPECT_EQ(h.hands[0].keypoints[0].score, 0.0);
  EXPECT_DOUBLE_EQ(h.hands[0].keypoints[1].score, 0.9);
  // Inside the first pixel's left half: negative but in the image.
  const KeypointFrame edge =
      ParseKeypointLine(Replace(KeypointFrameToJson(f), "100.25", "-0.25"), "x", 1);
  EXPECT_DOUBLE_EQ(edge.hands[0].keypoints[0].pixel.x(), -0.25);
}

TEST(KeypointsJsonl, StillImageLinesNameTheirImage) {
  KeypointFrame f = Sample();
  f.image = "photos/a b.jpg";
  const std::string line = KeypointFrameToJson(f, /*write_time=*/false);
  EXPECT_EQ(line.find("\"t\""), std::string::npos);
  const KeypointFrame g = ParseKeypointLine(line, "x", 1);
  EXPECT_EQ(g.image, "photos/a b.jpg");
  EXPECT_EQ(ParseKeypointLine(KeypointFrameToJson(Sample()), "x", 1).image, "");
  EXPECT_THROW(ParseKeypointLine(Replace(line, "\"photos/a b.jpg\"", "3"), "x", 1),
               Error);
}

TEST(RangingCalibrationJson, RoundTrips) {
  RangingCalibrationFile file;
  PalmCalibration s;
  s.side = HandSide::kLeft;
  s.triangle = {0.05, 0.07, 0.08};
  s.distance = 0.4;
  s.frames = 10;
  s.detector_contraction_px = 3.25;
  for (int k = 0; k < 5; ++k) s.layout[k] = {0.01 * k, -0.02 * k, 0.001};
  file.subject = s;
  PaperRangingParams p;
  p.population = {0.06, 0.08, 0.09};
  PolynomialModel m;
  m.degree = 1;
  m.coefficients = {0.5, -0.25};
  m.cv_rmse_by_degree = {INFINITY, 0.01};
  p.snn = m;
  file.paper = p;
  const RangingCalibrationFile g =
      ParseRangingCalibration(RangingCalibrationToJson(file), "c.json");
  ASSERT_TRUE(g.subject && g.paper && g.paper->snn);
  EXPECT_EQ(g.subject->side, HandSide::kLeft);
  EXPECT_EQ(g.subject->layout[3], s.layout[3]);
  EXPECT_EQ(g.subject->detector_contraction_px, 3.25);
  // Files written before the field existed read as "no contraction".
  std::string old_file = RangingCalibrationToJson(file);
  const std::string key = "\"detector_contraction_px\"";
  const std::size_t at = old_file.find(key);
  ASSERT_NE(at, std::string::npos);
  old_file.replace(at, old_file.find(',', at) + 1 - at, "");
  const RangingCalibrationFile h = ParseRangingCalibration(old_file, "old.json");
  ASSERT_TRUE(h.subject);
  EXPECT_EQ(h.subject->detector_contraction_px, 0.0);
  EXPECT_EQ(g.paper->snn->coefficients, m.coefficients);
  EXPECT_TRUE(std::isinf(g.paper->snn->cv_rmse_by_degree[0]));
  EXPECT_THROW(ParseRangingCalibration("{\"format\": \"other\"}", "c.json"), Error);
}

}  // namespace
}  // namespace hoikit
