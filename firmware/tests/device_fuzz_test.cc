// Fuzz-style tests of the device's serial input: random garbage, random framed
// bodies and mutated requests. Whatever arrives, the device answers each line with
// at most one well-formed line (a correct checksum, at most 200 bytes, `SEQ OK …`,
// `SEQ ERR CODE TEXT` or an event), answers garbage only with `0 ERR 1` or
// `0 ERR 2`, and never moves the motor unless a correctly framed ROT or HOME asked.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "fake_hardware.h"
#include "hoikit_fw/device.h"

namespace hoikit::firmware {
namespace {

using testing::FakeHardware;
using testing::Frame;

// A line the device wrote, checked: framed, short enough, and of a known shape.
// Returns its body.
std::string ExpectWellFormed(const std::string& line) {
  EXPECT_LE(line.size(), kMaxLineBytes) << line;
  EXPECT_FALSE(line.empty());
  if (line.empty()) return {};
  EXPECT_EQ(line.back(), '\n') << line;
  std::size_t body = 0;
  EXPECT_EQ(CheckFrame(line.data(), line.size() - 1, &body), FrameStatus::kOk) << line;
  const std::string text = line.substr(0, body);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  Request parsed;
  EXPECT_TRUE(ParseRequest(text.data(), text.size(), &parsed) ||
              text.rfind("0 ", 0) == 0)
      << text;
  const std::size_t space = text.find(' ');
  const std::string kind = text.substr(space + 1, 3);
  EXPECT_TRUE(kind == "OK" || kind.rfind("OK ", 0) == 0 || kind == "ERR" || kind == "EVT")
      << text;
  return text;
}

std::string RandomBytes(std::mt19937& rng, int max_size) {
  std::uniform_int_distribution<int> size(0, max_size), byte(0, 255);
  std::string s(size(rng), '\0');
  for (char& c : s) {
    c = static_cast<char>(byte(rng));
    if (c == '\n') c = 'n';  // one line per case: the '\n' is added by the caller
  }
  return s;
}

// Printable text made of protocol-like pieces, so that framed bodies reach the
// request parser and the verbs' argument checks.
std::string RandomBody(std::mt19937& rng) {
  static const char* const kPieces[] = {
      "1",    "65535", "0",     "-3",    "7",      "HELLO", "ID",   "LIGHT", "ROT",
      "HOME", "STOP",  "STATUS", "FSR",  "FSRCAL", "TRIG",  "STREAM", "all", "top",
      "300",  "1500",  "12.5",  "1e3",   "*",      "x",     "",      "500.0000001"};
  std::uniform_int_distribution<int> count(0, 7), piece(0, std::size(kPieces) - 1),
      spaces(0, 9);
  std::string body;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    if (i > 0) body += spaces(rng) == 0 ? "  " : " ";
    body += kPieces[piece(rng)];
  }
  return body;
}

class DeviceFuzzTest : public ::testing::Test {
 protected:
  DeviceFuzzTest() : device_(&hw_, DeviceConfig{}) { device_.Begin(); }

  std::vector<std::string> Feed(const std::string& bytes) {
    hw_.TakeLines();
    device_.Receive(bytes.data(), bytes.size());
    hw_.now_us += 1000;
    device_.Poll();
    return hw_.TakeLines();
  }

  FakeHardware hw_;
  Device device_;
};

TEST_F(DeviceFuzzTest, GarbageGetsAFramingErrorOrNothing) {
  std::mt19937 rng(2024);
  int errors = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string garbage = RandomBytes(rng, 400);
    const std::vector<std::string> out = Feed(garbage + "\n");
    ASSERT_LE(out.size(), 1u) << i;
    std::size_t body = 0;
    const FrameStatus frame = CheckFrame(garbage.data(), garbage.size(), &body);
    if (out.empty()) {
      // Only an empty line (or one that is just "\r") is ignored.
      ASSERT_EQ(frame, FrameStatus::kEmpty) << i;
      continue;
    }
    const std::string text = ExpectWellFormed(out[0]);
    if (frame != FrameStatus::kOk) {
      ASSERT_TRUE(text.rfind("0 ERR 1 ", 0) == 0 || text.rfind("0 ERR 2 ", 0) == 0) << text;
      ++errors;
    }
  }
  EXPECT_GT(errors, 19000);
  EXPECT_EQ(hw_.pulses, 0);
  EXPECT_FALSE(device_.moving());
}

TEST_F(DeviceFuzzTest, FramedRandomBodiesGetOneWellFormedAnswer) {
  std::mt19937 rng(99);
  for (int i = 0; i < 20000; ++i) {
    const std::string body = RandomBody(rng);
    const std::vector<std::string> out = Feed(Frame(body));
    ASSERT_LE(out.size(), 2u) << body;  // a reply, and maybe an EVT DONE
    if (out.empty()) {
      ASSERT_TRUE(body.empty()) << body;
      continue;
    }
    for (const std::string& line : out) ExpectWellFormed(line);
    Request request;
    if (!ParseRequest(body.data(), body.size(), &request)) {
      ASSERT_EQ(ExpectWellFormed(out[0]).rfind("0 ERR 2 ", 0), 0u) << body;
    } else {
      // The reply carries the request's SEQ.
      ASSERT_EQ(ExpectWellFormed(out[0]).rfind(std::to_string(request.seq) + " ", 0), 0u)
          << body << " -> " << out[0];
    }
  }
  // Without HOME succeeding nothing can rotate; HOME may have run (it is in the mix).
  if (device_.counters().rotations + device_.counters().homings == 0) {
    EXPECT_EQ(hw_.pulses, 0);
  }
}

TEST_F(DeviceFuzzTest, MutatedRequestsNeverExecute) {
  // One changed byte, or two adjacent ones: an error burst of at most 16 bits, which
  // CRC-16 always detects; so "3 HOME 300" never becomes another request, and is
  // refused unless the change left it meaning the same (a hex digit's case).
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string body = "3 HOME 300";
  const std::string request = Frame(body);
  int refused = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string mutated = request;
    const int width = 1 + i % 2;
    std::uniform_int_distribution<std::size_t> where(0, mutated.size() - 1 - width);
    const std::size_t at = where(rng);
    for (int f = 0; f < width; ++f) {
      char c = static_cast<char>(byte(rng));
      if (c == '\n') c = '\r';
      mutated[at + f] = c;
    }
    std::size_t body_size = 0;
    if (CheckFrame(mutated.data(), mutated.size() - 1, &body_size) == FrameStatus::kOk &&
        mutated.compare(0, body_size, body) == 0) {
      continue;  // the same request
    }
    const std::vector<std::string> out = Feed(mutated);
    ASSERT_EQ(out.size(), 1u) << mutated;
    ASSERT_EQ(ExpectWellFormed(out[0]).rfind("0 ERR ", 0), 0u) << mutated << " -> " << out[0];
    ++refused;
  }
  EXPECT_GT(refused, 19000);
  EXPECT_EQ(hw_.pulses, 0);
  EXPECT_EQ(device_.counters().requests, 0u);
}

TEST_F(DeviceFuzzTest, ByteByByteAndSplitDeliveryGiveTheSameAnswers) {
  const std::string requests = Frame("1 HELLO 1") + "garbage\r\n" + Frame("2 ID") +
                               std::string(500, '#') + "\n" + Frame("3 STATUS");
  hw_.TakeLines();
  device_.Receive(requests.data(), requests.size());
  const std::vector<std::string> whole = hw_.TakeLines();
  FakeHardware hw2;
  hw2.now_us = hw_.now_us;
  Device device2(&hw2, DeviceConfig{});
  device2.Begin();
  for (char c : requests) device2.Receive(&c, 1);
  EXPECT_EQ(hw2.TakeLines(), whole);
  ASSERT_EQ(whole.size(), 5u);
  EXPECT_EQ(whole[1], Frame("0 ERR 1 checksum missing"));
  EXPECT_EQ(whole[3], Frame("0 ERR 2 line too long"));
}

}  // namespace
}  // namespace hoikit::firmware
