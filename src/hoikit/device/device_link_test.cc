// The faulty link: rates, what a garbled line looks like, latency, determinism.
#include "hoikit/device/device_link.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "hoikit/core/error.h"

#include "hoikit/device/device_port.h"
#include "hoikit_firmware.h"

namespace hoikit {
namespace {

std::string Framed(const std::string& body) {
  firmware::LineWriter writer;
  writer.AddText(body.c_str());
  std::size_t size = 0;
  const char* line = writer.Finish(&size);
  return std::string(line, size);
}

// Queues `lines`, flushes them through a terminal and reads back what arrives.
std::vector<std::string> RoundTrip(DeviceLink& link, const std::vector<std::string>& lines) {
  PseudoTerminal pty = PseudoTerminal::Open();
  testing::DevicePort port(pty.path());
  std::vector<std::string> received;
  for (const std::string& line : lines) {
    link.Queue(line.data(), line.size(), 0);
    link.Flush(0, &pty);
    while (auto got = port.ReadLine(0)) received.push_back(*got);
  }
  while (auto got = port.ReadLine(50)) received.push_back(*got);
  return received;
}

TEST(DeviceLink, GarblesOneByteOfRepliesOnlyAndTheChecksumCatchesIt) {
  LinkFaultOptions options;
  options.garble_rate = 1.0;
  DeviceLink link(options, 7);
  const std::vector<std::string> sent = {Framed("4 OK 160 733"), Framed("0 EVT DONE 160 9"),
                                         Framed("5 ERR 5 busy: the gripper is moving")};
  const std::vector<std::string> got = RoundTrip(link, sent);
  ASSERT_EQ(got.size(), 3u);
  for (int i : {0, 2}) {
    const std::string original = sent[i].substr(0, sent[i].size() - 1);
    ASSERT_EQ(got[i].size(), original.size());
    int changed = 0;
    for (std::size_t b = 0; b < original.size(); ++b) changed += got[i][b] != original[b];
    EXPECT_EQ(changed, 1) << got[i];
    EXPECT_FALSE(testing::CheckedBody(got[i]).has_value()) << got[i];
  }
  EXPECT_EQ(got[1] + "\n", sent[1]);  // events pass untouched
  EXPECT_EQ(link.counters().garbled, 2u);
  EXPECT_EQ(link.counters().replies, 2u);
}

TEST(DeviceLink, RatesAreWhatWasAskedAndTheSeedRepeatsThem) {
  LinkFaultOptions options;
  options.garble_rate = 0.05;
  options.drop_rate = 0.02;
  const auto run = [&](std::uint64_t seed) {
    DeviceLink link(options, seed);
    const std::string reply = Framed("17 OK 1 2 3");
    std::string pattern;
    for (int i = 0; i < 20000; ++i) {
      const SimulatedLinkCounters before = link.counters();
      link.Queue(reply.data(), reply.size(), 0);
      link.DiscardQueued();
      pattern += link.counters().dropped > before.dropped   ? 'd'
                 : link.counters().garbled > before.garbled ? 'g'
                                                            : '.';
    }
    return std::make_pair(link.counters(), pattern);
  };
  const auto [counters, pattern] = run(11);
  // Binomial: 20000 draws, 3 sigma.
  EXPECT_NEAR(counters.dropped / 20000.0, 0.02, 3 * std::sqrt(0.02 * 0.98 / 20000));
  EXPECT_NEAR(counters.garbled / 20000.0, 0.05 * 0.98, 3 * std::sqrt(0.05 * 0.95 / 20000));
  EXPECT_TRUE(run(11).second == pattern);  // (not EXPECT_EQ: 20000 characters)
  EXPECT_FALSE(run(12).second == pattern);
}

TEST(DeviceLink, DelaysEveryLine) {
  LinkFaultOptions options;
  options.latency_ms = 30;
  DeviceLink link(options, 1);
  PseudoTerminal pty = PseudoTerminal::Open();
  testing::DevicePort port(pty.path());
  const std::string event = Framed("0 EVT DONE 0 1");
  link.Queue(event.data(), event.size(), 1000);
  EXPECT_EQ(link.MicrosUntilDue(1000, 1000000), 30000u);
  link.Flush(30999, &pty);
  EXPECT_FALSE(port.ReadLine(20).has_value());
  link.Flush(31000, &pty);
  EXPECT_EQ(port.ReadLine(200).value_or("") + "\n", event);
}

TEST(DeviceLink, ChecksItsOptions) {
  LinkFaultOptions bad;
  bad.garble_rate = 1.5;
  EXPECT_THROW(bad.Check(), Error);
  bad = LinkFaultOptions{};
  bad.latency_ms = -1;
  EXPECT_THROW(bad.Check(), Error);
}

}  // namespace
}  // namespace hoikit
