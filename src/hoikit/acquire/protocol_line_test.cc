#include "hoikit/acquire/protocol_line.h"

#include <gtest/gtest.h>

#include "hoikit/acquire/crc16.h"

namespace hoikit {
namespace {

std::string Unterminated(const std::string& body) {
  std::string line = FrameLine(body);
  line.pop_back();
  return line;
}

TEST(ProtocolLine, FramesWithUpperCaseCrc) {
  EXPECT_EQ(FrameLine("123456789"), "123456789*29B1\n");
  EXPECT_EQ(RequestBody(4, "ROT", {"160", "300", "1500"}), "4 ROT 160 300 1500");
  EXPECT_EQ(RequestBody(2, "ID", {}), "2 ID");
}

TEST(ProtocolLine, SequenceWrapsFrom65535To1) {
  EXPECT_EQ(NextSeq(1), 2);
  EXPECT_EQ(NextSeq(65534), 65535);
  EXPECT_EQ(NextSeq(65535), 1);
}

TEST(ProtocolLine, ParsesRepliesErrorsAndEvents) {
  const DeviceLine ok = ParseDeviceLine(Unterminated("4 OK 160 733"));
  ASSERT_EQ(ok.problem, LineProblem::kNone);
  EXPECT_EQ(ok.seq, 4);
  EXPECT_EQ(ok.kind, DeviceLineKind::kOk);
  EXPECT_EQ(ok.values, (std::vector<std::string>{"160", "733"}));

  const DeviceLine err = ParseDeviceLine(Unterminated("7 ERR 4 VMAX must be 1-500") + "\r");
  ASSERT_EQ(err.problem, LineProblem::kNone);
  EXPECT_EQ(err.kind, DeviceLineKind::kError);
  EXPECT_EQ(err.error_code, 4);
  EXPECT_EQ(err.error_text, "VMAX must be 1-500");

  const DeviceLine event = ParseDeviceLine(Unterminated("0 EVT DONE 160 11161"));
  ASSERT_EQ(event.problem, LineProblem::kNone);
  EXPECT_EQ(event.kind, DeviceLineKind::kEvent);
  EXPECT_EQ(event.event, "DONE");
  EXPECT_EQ(event.values, (std::vector<std::string>{"160", "11161"}));

  const DeviceLine bare = ParseDeviceLine(Unterminated("3 OK"));
  ASSERT_EQ(bare.problem, LineProblem::kNone);
  EXPECT_TRUE(bare.values.empty());
}

TEST(ProtocolLine, RejectsWrongChecksums) {
  std::string line = Unterminated("4 OK 160 733");
  line[2] = 'X';
  EXPECT_EQ(ParseDeviceLine(line).problem, LineProblem::kChecksum);
  EXPECT_EQ(ParseDeviceLine("4 OK 160 733").problem, LineProblem::kChecksum);
  EXPECT_EQ(ParseDeviceLine("4 OK*29b1").problem, LineProblem::kChecksum);  // lower case
  EXPECT_EQ(ParseDeviceLine("").problem, LineProblem::kChecksum);
}

TEST(ProtocolLine, RejectsBadSyntaxUnderAValidChecksum) {
  for (const char* body : {"OK 1", "x OK", "70000 OK", "4 MAYBE", "4", "4  OK", "4 OK ",
                           "-1 OK", "3 ERR", "3 ERR x", "5 EVT DONE 1"}) {
    EXPECT_EQ(ParseDeviceLine(Unterminated(body)).problem, LineProblem::kSyntax) << body;
  }
  const std::string too_long = Unterminated("1 OK " + std::string(200, 'a'));
  EXPECT_EQ(ParseDeviceLine(too_long).problem, LineProblem::kSyntax);
}

TEST(ProtocolLine, FuzzedLinesNeverCrashAndRarelyPass) {
  // Random changes of one to three bytes of a valid line: the parser never crashes and
  // returns a problem for all of them but the rare CRC-16 collision (one in 65536 for
  // changes that are not a single burst, none for a burst of up to 16 bits).
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<unsigned>(state >> 33);
  };
  const std::string valid = Unterminated("12 OK 1 0 1 0 5000");
  int passed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string line = valid;
    const int edits = 1 + static_cast<int>(next() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = next() % line.size();
      line[at] = static_cast<char>(line[at] ^ (1 + next() % 255));  // always a change
    }
    const DeviceLine parsed = ParseDeviceLine(line);
    if (parsed.problem == LineProblem::kNone && line != valid) ++passed;
  }
  EXPECT_LE(passed, 3);
}

}  // namespace
}  // namespace hoikit
