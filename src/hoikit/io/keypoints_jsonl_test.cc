#include "hoikit/io/keypoints_jsonl.h"

#include <gtest/gtest.h>

#include <sstream>

#include "hoikit/core/error.h"
#include "hoikit/io/ranging_calibration_json.h"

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

TEST(RangingCalibrationJson, RoundTrips) {
  RangingCalibrationFile file;
  PalmCalibration s;
  s.side = HandSide::kLeft;
  s.triangle = {0.05, 0.07, 0.08};
  s.distance = 0.4;
  s.frames = 10;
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
  EXPECT_EQ(g.paper->snn->coefficients, m.coefficients);
  EXPECT_TRUE(std::isinf(g.paper->snn->cv_rmse_by_degree[0]));
  EXPECT_THROW(ParseRangingCalibration("{\"format\": \"other\"}", "c.json"), Error);
}

}  // namespace
}  // namespace hoikit
