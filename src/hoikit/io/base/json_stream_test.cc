#include "hoikit/io/base/json_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  static const testing::TempDir dir("json_stream_test");
  const std::string path = (dir / name).string();
  testing::WriteText(path, text);
  return path;
}

// Reads a file holding one list of point lists.
std::vector<Eigen::Matrix3Xd> ReadFrames(const std::string& path) {
  JsonListStream in(path);
  const ErrorLocation where(path);
  if (!in.EnterList()) ThrowBadInput("not a list", where);
  std::vector<Eigen::Matrix3Xd> frames;
  while (in.NextElement(where)) {
    frames.push_back(in.Points({path, 0, "[" + std::to_string(frames.size()) + "]"}));
  }
  in.ExpectEnd();
  return frames;
}

// "field|message" of the error reading `text` throws.
std::string ErrorOf(const std::string& text) {
  const std::string path = Write("bad.json", text);
  try {
    ReadFrames(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().file, path);
    return e.where().field + "|" + e.message();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

// A frame of `n` points whose coordinates are written with 17 significant digits;
// `values` gets what strtod reads from the same text (the correctly rounded doubles).
std::string Frame(int n, int seed, std::vector<double>* values) {
  std::string text = "[";
  char number[40];
  for (int i = 0; i < n; ++i) {
    text += i ? ", [" : "[";
    for (int c = 0; c < 3; ++c) {
      std::snprintf(number, sizeof(number), "%.17g",
                    std::sin(seed * 7.1 + i * 0.37 + c) * 0.3 + 1e-9 * c);
      values->push_back(std::strtod(number, nullptr));
      text += (c ? ", " : "") + std::string(number);
    }
    text += "]";
  }
  return text + "]";
}

TEST(JsonListStream, ReadsFramesAcrossBlocksAndAFrameLargerThanABlock) {
  // 80 frames of 778 points (~4 MB) around one frame of three points spread over 6 MB
  // of white space (more than a 4 MiB block): the values are strtod's, bit for bit.
  std::vector<std::vector<double>> expected;
  std::string text = "[\n";
  for (int f = 0; f < 81; ++f) {
    expected.emplace_back();
    std::string frame = Frame(f == 40 ? 3 : 778, f, &expected.back());
    if (f == 40) frame.insert(frame.find(',') + 1, std::string(6 << 20, ' '));
    text += (f ? ",\n " : " ") + frame;
  }
  text += "\n]\n";
  const std::vector<Eigen::Matrix3Xd> frames = ReadFrames(Write("big.json", text));
  ASSERT_EQ(frames.size(), 81u);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    ASSERT_EQ(static_cast<std::size_t>(frames[f].size()), expected[f].size()) << f;
    for (std::size_t k = 0; k < expected[f].size(); ++k) {
      ASSERT_EQ(frames[f].data()[k], expected[f][k]) << f << " " << k;
    }
  }
}

TEST(JsonListStream, NullNaNAndInfinityAreNaNAndStringsAreSkipped) {
  const std::vector<Eigen::Matrix3Xd> f =
      ReadFrames(Write("nan.json", "[[[null, NaN, -Infinity]], [], [[1e-3, 2, -0.5]]]"));
  ASSERT_EQ(f.size(), 3u);
  EXPECT_TRUE(f[0].array().isNaN().all());
  EXPECT_EQ(f[1].cols(), 0);
  EXPECT_EQ(f[2](0, 0), 1e-3);
  EXPECT_EQ(f[2](2, 0), -0.5);
  // A string holding brackets and a comma does not end the frame early.
  EXPECT_EQ(ErrorOf(R"([[[1, 2, "],[\"]"]], [[1, 2, 3]]])"), "[0][0]|expected a number");
}

TEST(JsonListStream, ErrorsNameTheFrameAndThePoint) {
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]], [[1, 2, 3], [4, 1e999, 6]]]"),
            "[1][1]|not valid JSON: a malformed number, or one beyond a double's range");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]], [[1, 2, 3], [4, true, 6]]]"),
            "[1][1]|expected a number");
  EXPECT_EQ(ErrorOf("[[[1, 2]]]"), "[0][0]|expected [x, y, z]");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3, 4]]]"), "[0][0]|expected [x, y, z]");
  EXPECT_EQ(ErrorOf("[[1, 2, 3]]"), "[0][0]|expected [x, y, z]");
  EXPECT_EQ(ErrorOf("[5]"), "[0]|expected a list of [x, y, z]");
  EXPECT_EQ(ErrorOf("[{\"a\": 1}]"), "[0]|expected a list of [x, y, z]");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]],]").substr(0, 16), "|not valid JSON:");
  EXPECT_EQ(ErrorOf("[,[[1, 2, 3]]]").substr(0, 19), "[0]|not valid JSON:");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]] [[1, 2, 3]]]").substr(0, 16), "|not valid JSON:");
  EXPECT_EQ(ErrorOf("[[[1, 2 3]]]").substr(0, 22), "[0][0]|not valid JSON:");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]]] x"), "|not valid JSON: text after the JSON value");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]], [[1, 2"),
            "[1]|not valid JSON: the file ends inside a value");
  EXPECT_EQ(ErrorOf("[[[1, 2, 3]]"), "|not valid JSON: the file ends inside a list");
  EXPECT_EQ(ErrorOf(" \n\t"), "|the file is empty");
}

TEST(JsonListStream, AMissingFileIsBadInput) {
  try {
    JsonListStream in("/nonexistent/pred.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_EQ(e.where().file, "/nonexistent/pred.json");
  }
}

}  // namespace
}  // namespace hoikit
