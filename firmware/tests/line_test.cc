// Line framing (CheckFrame, LineWriter) and splitting (LineReader).
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "fake_hardware.h"
#include "hoikit_fw/line_frame.h"
#include "hoikit_fw/line_reader.h"

namespace hoikit::firmware {
namespace {

using testing::Frame;

FrameStatus Check(const std::string& line, std::size_t* body = nullptr) {
  std::size_t size = 0;
  const FrameStatus status = CheckFrame(line.data(), line.size(), &size);
  if (body != nullptr) *body = size;
  return status;
}

std::string Unterminated(const std::string& body) {
  std::string line = Frame(body);
  line.pop_back();
  return line;
}

TEST(CheckFrame, AcceptsAGoodLineWithOrWithoutCarriageReturn) {
  std::size_t body = 0;
  EXPECT_EQ(Check("123456789*29B1", &body), FrameStatus::kOk);
  EXPECT_EQ(body, 9u);
  EXPECT_EQ(Check("123456789*29b1\r", &body), FrameStatus::kOk);
  EXPECT_EQ(body, 9u);
  EXPECT_EQ(Check(Unterminated("1 HELLO 1")), FrameStatus::kOk);
}

TEST(CheckFrame, SortsOutEmptyMissingAndBadChecksums) {
  EXPECT_EQ(Check(""), FrameStatus::kEmpty);
  EXPECT_EQ(Check("\r"), FrameStatus::kEmpty);
  EXPECT_EQ(Check("1 HELLO 1"), FrameStatus::kMissingChecksum);
  EXPECT_EQ(Check("1 HE"), FrameStatus::kMissingChecksum);
  EXPECT_EQ(Check("123456789*29B2"), FrameStatus::kBadChecksum);
  EXPECT_EQ(Check("123456789*29B"), FrameStatus::kBadChecksum);
  EXPECT_EQ(Check("123456789*29BG"), FrameStatus::kBadChecksum);
  EXPECT_EQ(Check("*FFFF"), FrameStatus::kOk);  // an empty body: framing is fine
  EXPECT_EQ(Check("12345*789*29B1"), FrameStatus::kBadChecksum);
}

TEST(LineWriter, BuildsFieldsAndTheChecksum) {
  LineWriter writer;
  writer.AddUint(4).AddText("OK").AddInt(-160).AddFixed(1.23456, 2).AddHex2(0x0B);
  writer.AddText("a").AppendText(",b");
  std::size_t size = 0;
  const char* line = writer.Finish(&size);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(std::string(line, size), Frame("4 OK -160 1.23 0B a,b"));
}

TEST(LineWriter, FixedPointRoundsAndKeepsItsDecimals) {
  const auto fixed = [](double v, int d) {
    LineWriter writer;
    writer.AddFixed(v, d);
    std::size_t size = 0;
    return std::string(writer.Finish(&size), writer.body_size());
  };
  EXPECT_EQ(fixed(0.0, 4), "0.0000");
  EXPECT_EQ(fixed(2.5, 0), "3");
  EXPECT_EQ(fixed(-0.00001, 4), "0.0000");  // no "-0.0000"
  EXPECT_EQ(fixed(-1.23456, 3), "-1.235");
  EXPECT_EQ(fixed(9.99996, 4), "10.0000");
  EXPECT_EQ(fixed(123456.5, 6), "123456.500000");
}

TEST(LineWriter, RefusesALineThatWouldBeTooLong) {
  LineWriter writer;
  for (int i = 0; i < 40; ++i) writer.AddText("abcd");  // 40 * 5 - 1 = 199 bytes
  std::size_t size = 0;
  EXPECT_EQ(writer.Finish(&size), nullptr);
  EXPECT_TRUE(writer.overflowed());
  writer.Clear();
  const std::string longest(kMaxBodyBytes, 'x');
  writer.AddText(longest.c_str());
  const char* line = writer.Finish(&size);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(size, kMaxLineBytes);
  writer.AddText("late");  // after Finish(): refused, not appended
  EXPECT_EQ(writer.Finish(&size), nullptr);
}

TEST(LineWriter, RefusesNonFiniteNumbers) {
  for (double bad : {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    LineWriter writer;
    writer.AddFixed(bad, 2);
    std::size_t size = 0;
    EXPECT_EQ(writer.Finish(&size), nullptr);
  }
}

std::vector<std::string> Split(LineReader& reader, const std::string& bytes,
                               int* too_long) {
  std::vector<std::string> lines;
  for (char c : bytes) {
    switch (reader.Push(c)) {
      case LineReader::Event::kLine:
        lines.emplace_back(reader.line(), reader.size());
        break;
      case LineReader::Event::kTooLong:
        ++*too_long;
        break;
      case LineReader::Event::kNone:
        break;
    }
  }
  return lines;
}

TEST(LineReader, SplitsLinesAndDropsTooLongOnesWhole) {
  LineReader reader;
  int too_long = 0;
  const std::string longest(kMaxLineBytes - 1, 'a');
  const std::string bytes = "one\r\n\ntwo\n" + longest + "\n" + longest + "\r\n" +
                            longest + "b\n" + std::string(5000, 'z') + "\nthree\n";
  const std::vector<std::string> lines = Split(reader, bytes, &too_long);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], "one\r");
  EXPECT_EQ(lines[1], "");
  EXPECT_EQ(lines[2], "two");
  EXPECT_EQ(lines[3], longest);
  EXPECT_EQ(lines[4], longest + "\r");
  EXPECT_EQ(lines[5], "three");
  EXPECT_EQ(too_long, 2);
}

}  // namespace
}  // namespace hoikit::firmware
