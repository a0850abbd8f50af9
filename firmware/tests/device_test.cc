// The device core through its serial interface, on FakeHardware: handshake and
// identity, motion (timing, exact steps, homing, STOP), idempotent retries, faults,
// lights, forces, triggers and streaming.
#include "hoikit_fw/device.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fake_hardware.h"

namespace hoikit::firmware {
namespace {

using testing::FakeHardware;
using testing::Frame;
using Lines = std::vector<std::string>;

class DeviceTest : public ::testing::Test {
 protected:
  DeviceTest() : device_(&hw_, Config()) { device_.Begin(); }

  static DeviceConfig Config() {
    DeviceConfig config;
    config.serial = "TEST-1";
    return config;
  }
  Lines Send(const std::string& body) { return testing::Send(device_, hw_, body); }
  void RunUntilIdle() { testing::RunUntilIdle(device_, hw_); }
  void Home() {
    const std::string seq = std::to_string(next_home_seq_++);
    ASSERT_EQ(Send(seq + " HOME 500"), Lines{Frame(seq + " OK")});
    RunUntilIdle();
    ASSERT_TRUE(device_.homed());
    hw_.TakeLines();
  }

  FakeHardware hw_;
  Device device_;
  int next_home_seq_ = 900;
};

TEST_F(DeviceTest, HandshakeAndIdentity) {
  EXPECT_TRUE(Config().Valid());
  EXPECT_EQ(Send("1 HELLO 1"), Lines{Frame("1 OK hoikit-box 1 0.3.0 TEST-1")});
  EXPECT_EQ(Send("2 HELLO 2"),
            Lines{Frame("2 ERR 7 unsupported protocol version; this device speaks 1")});
  EXPECT_EQ(Send("3 ID"), Lines{Frame("3 OK hoikit-box 1 0.3.0 TEST-1 3200 "
                                      "left,right,top,front thumb,index,middle,pinky")});
  EXPECT_EQ(Send("4 FLY"), Lines{Frame("4 ERR 3 unknown verb")});
  EXPECT_EQ(Send("5 ID 1"), Lines{Frame("5 ERR 4 ID takes no arguments")});
}

TEST(DeviceExample, TheProtocolDocumentsExampleByteForByte) {
  // docs/protocol.md "Example", with its checksums.
  testing::FakeHardware hw;
  DeviceConfig config;
  config.serial = "ESP32-7C9EBD0A1B2C";
  Device device(&hw, config);
  device.Begin();
  const auto exchange = [&](const std::string& line) {
    hw.TakeLines();
    device.Receive(line.data(), line.size());
    return hw.TakeLines();
  };
  EXPECT_EQ(exchange("1 HELLO 1*B18E\n"),
            Lines{"1 OK hoikit-box 1 0.3.0 ESP32-7C9EBD0A1B2C*BA2E\n"});
  EXPECT_EQ(exchange("2 ID*7C93\n"),
            Lines{"2 OK hoikit-box 1 0.3.0 ESP32-7C9EBD0A1B2C 3200 left,right,top,front "
                  "thumb,index,middle,pinky*1B96\n"});
  hw.physical_position = 300;
  EXPECT_EQ(exchange("3 HOME 300*6B8F\n"), Lines{"3 OK*516E\n"});
  testing::RunUntilIdle(device, hw);
  EXPECT_EQ(exchange("4 ROT 160 300 1500*C0B8\n"), Lines{"4 OK 160 733*10E4\n"});
}

TEST_F(DeviceTest, FramingErrorsAnswerWithSeqZero) {
  hw_.TakeLines();
  const std::string no_crc = "1 HELLO 1\n";
  device_.Receive(no_crc.data(), no_crc.size());
  EXPECT_EQ(hw_.TakeLines(), Lines{Frame("0 ERR 1 checksum missing")});
  std::string bad = Frame("1 HELLO 1");
  bad[2] = 'J';
  device_.Receive(bad.data(), bad.size());
  EXPECT_EQ(hw_.TakeLines(), Lines{Frame("0 ERR 1 checksum")});
  EXPECT_EQ(Send("x HELLO 1"), Lines{Frame("0 ERR 2 syntax")});
  const std::string long_line = std::string(300, 'a') + "\n";
  device_.Receive(long_line.data(), long_line.size());
  EXPECT_EQ(hw_.TakeLines(), Lines{Frame("0 ERR 2 line too long")});
  device_.Receive("\r\n\n", 3);
  EXPECT_TRUE(hw_.TakeLines().empty());
}

TEST_F(DeviceTest, RotateBeforeHomeIsRefused) {
  EXPECT_EQ(Send("1 ROT 160 300 1500"), Lines{Frame("1 ERR 8 not homed: HOME first")});
  EXPECT_EQ(hw_.pulses, 0);
}

TEST_F(DeviceTest, HomeFindsTheSwitchEdgeFromEitherSide) {
  for (std::int64_t start : {0LL, 1234LL, -10LL, 3190LL, -5000LL}) {
    SCOPED_TRACE(start);
    hw_.physical_position = start;
    Home();
    const std::int64_t phase = ((hw_.physical_position % 3200) + 3200) % 3200;
    EXPECT_EQ(phase, 0);  // home is the switch's edge
    EXPECT_EQ(device_.position(), 0);
    EXPECT_EQ(device_.faults(), 0);
  }
}

TEST_F(DeviceTest, HomeWithoutASwitchIsAFault) {
  hw_.has_switch = false;
  hw_.physical_position = 500;
  EXPECT_EQ(Send("1 HOME 500"), Lines{Frame("1 OK")});
  RunUntilIdle();
  EXPECT_FALSE(device_.homed());
  EXPECT_EQ(device_.faults(), kFaultStall);
  EXPECT_EQ(hw_.physical_position, 500 - 3600);  // searched 9/8 of a revolution
}

TEST_F(DeviceTest, RotateTakesThePlannedTimeAndExactSteps) {
  Home();
  const std::int64_t start_position = hw_.physical_position;
  const std::uint64_t start_us = hw_.now_us;
  EXPECT_EQ(Send("2 ROT 160 300 1500"), Lines{Frame("2 OK 160 733")});
  EXPECT_TRUE(device_.moving());
  EXPECT_EQ(Send("3 ROT 5 300 1500"), Lines{Frame("3 ERR 5 busy: the gripper is moving")});
  const Lines status = Send("4 STATUS");
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].rfind("4 OK ", 0), 0u);
  RunUntilIdle();
  const Lines done = hw_.TakeLines();
  ASSERT_EQ(done.size(), 1u);
  const std::uint64_t end_ms = hw_.now_us / 1000;
  EXPECT_EQ(done[0], Frame("0 EVT DONE 160 " + std::to_string(end_ms)));
  EXPECT_EQ(hw_.physical_position - start_position, 160);
  EXPECT_NEAR((hw_.now_us - start_us) * 1e-3, 733.3, 0.1);  // within one 50 us tick
  EXPECT_EQ(Send("5 STATUS"), Lines{Frame("5 OK 160 0 1 00 " + std::to_string(end_ms))});
  // Negative rotation back.
  EXPECT_EQ(Send("6 ROT -160 500 5000"), Lines{Frame("6 OK 0 420")});
  RunUntilIdle();
  EXPECT_EQ(hw_.physical_position, start_position);
}

TEST_F(DeviceTest, PulseTimesFollowTheProfile) {
  Home();
  hw_.step_times_us.clear();
  const std::uint64_t start_us = hw_.now_us;
  Send("2 ROT 400 250 800");
  RunUntilIdle();
  const MotionProfile profile = MotionProfile::RestToRest(400, 250, 800);
  ASSERT_EQ(hw_.step_times_us.size(), 400u);
  double worst = 0;
  for (int k = 1; k <= 400; ++k) {
    const double late = (hw_.step_times_us[k - 1] - start_us) * 1e-6 - profile.StepTime(k);
    worst = std::max(worst, std::fabs(late));
    ASSERT_GE(late, -1e-9);  // never early
  }
  EXPECT_LE(worst, 50e-6 + 1e-9);  // late by at most one polling tick
}

TEST_F(DeviceTest, RetriedRotateIsNotExecutedTwice) {
  Home();
  const Lines first = Send("7 ROT 320 400 2000");
  ASSERT_EQ(first, Lines{Frame("7 OK 320 1000")});
  // The host lost the reply and retries with the same SEQ: the same bytes, no motion.
  EXPECT_EQ(Send("7 ROT 320 400 2000"), first);
  testing::RunFor(device_, hw_, 200000);
  EXPECT_EQ(Send("7 ROT 320 400 2000"), first);  // also while moving: no ERR 5
  RunUntilIdle();
  EXPECT_EQ(Send("7 ROT 320 400 2000"), first);  // and after it
  RunUntilIdle();
  EXPECT_EQ(device_.position(), 320);
  EXPECT_EQ(device_.counters().replays, 3u);
  // A new SEQ is a new request.
  EXPECT_EQ(Send("8 ROT 320 400 2000"), Lines{Frame("8 OK 640 1000")});
  RunUntilIdle();
  EXPECT_EQ(device_.position(), 640);
}

TEST_F(DeviceTest, HelloStartsANewSessionAndIsAlwaysExecuted) {
  Home();
  Send("5 ROT 10 100 1000");
  RunUntilIdle();
  // A new host process starts again at SEQ 5 after its HELLO: executed, not replayed.
  EXPECT_EQ(Send("5 HELLO 1"), Lines{Frame("5 OK hoikit-box 1 0.3.0 TEST-1")});
  EXPECT_EQ(Send("5 HELLO 1"), Lines{Frame("5 OK hoikit-box 1 0.3.0 TEST-1")});
  EXPECT_EQ(Send("6 STATUS").size(), 1u);
  EXPECT_EQ(Send("7 ROT 10 100 1000"), Lines{Frame("7 OK 20 200")});
  EXPECT_EQ(device_.counters().replays, 0u);
}

TEST_F(DeviceTest, StopBrakesAndReportsWhereItWillRest) {
  Home();
  Send("2 ROT 3000 400 1000");
  testing::RunFor(device_, hw_, 1000000);  // cruising at 400 steps/s
  const Lines reply = Send("3 STOP");
  ASSERT_EQ(reply.size(), 1u);
  const int rest = std::stoi(reply[0].substr(5));
  EXPECT_GT(rest, device_.position());
  RunUntilIdle();
  EXPECT_EQ(device_.position(), rest);
  EXPECT_EQ(hw_.physical_position, rest);
  // A 0.4 s ramp (80 steps), 0.6 s cruising (240), then 400^2 / 2000 = 80 steps of
  // braking.
  EXPECT_NEAR(rest, 80 + 240 + 80, 1);
  EXPECT_EQ(Send("4 STOP"), Lines{Frame("4 OK " + std::to_string(rest))});
}

TEST_F(DeviceTest, StallStopsTheMotionAndNeedsHome) {
  Home();
  hw_.stall_at_pulse = hw_.pulses + 50;  // the 50th step of the next motion is lost
  Send("2 ROT 160 300 1500");
  RunUntilIdle();
  const Lines done = hw_.TakeLines();
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].rfind("0 EVT DONE 49 ", 0), 0u) << done[0];
  EXPECT_EQ(device_.position(), 49);
  EXPECT_EQ(device_.faults(), kFaultStall);
  EXPECT_EQ(Send("3 STATUS")[0].substr(0, 15), "3 OK 49 0 1 01 ");
  EXPECT_EQ(Send("4 ROT 10 300 1500"), Lines{Frame("4 ERR 6 fault: see STATUS; HOME clears it")});
  hw_.stall_at_pulse = -1;
  Home();
  EXPECT_EQ(device_.faults(), 0);
  EXPECT_EQ(Send("5 ROT 10 300 1500"), Lines{Frame("5 OK 10 163")});
}

TEST_F(DeviceTest, ArgumentsAreChecked) {
  Home();
  const std::int64_t pulses = hw_.pulses;
  for (const char* bad : {"ROT", "ROT 10 300", "ROT 10 300 1500 1", "ROT x 300 1500",
                          "ROT 1000001 300 1500", "ROT 10 0 1500", "ROT 10 500.5 1500",
                          "ROT 10 300 0", "ROT 10 300 5001", "HOME 0", "HOME", "LIGHT top",
                          "LIGHT back 50", "LIGHT top 101", "STREAM 101", "STREAM -1",
                          "FSRCAL 5", "FSRCAL ring", "HELLO one"}) {
    const Lines reply = Send(std::string("11 ") + bad);
    ASSERT_EQ(reply.size(), 1u) << bad;
    EXPECT_EQ(reply[0].rfind("11 ERR 4 ", 0), 0u) << bad << " -> " << reply[0];
    Send("12 STATUS");  // a new SEQ, so the next bad request is executed
  }
  EXPECT_EQ(hw_.pulses, pulses);  // nothing moved
  EXPECT_FALSE(device_.moving());
}

TEST_F(DeviceTest, LightsTakePercentages) {
  EXPECT_EQ(Send("1 LIGHT all 80"), Lines{Frame("1 OK")});
  for (int i = 0; i < kPanels; ++i) EXPECT_EQ(hw_.light[i], 8000);
  EXPECT_EQ(Send("2 LIGHT top 12.5"), Lines{Frame("2 OK")});
  EXPECT_EQ(hw_.light[2], 1250);
  EXPECT_EQ(device_.light(2), 1250);
  EXPECT_EQ(Send("3 LIGHT 1 0"), Lines{Frame("3 OK")});  // by number
  EXPECT_EQ(hw_.light[0], 0);
}

TEST_F(DeviceTest, ForcesThroughTheCalibration) {
  hw_.adc[0] = 2730;  // r = 2
  hw_.adc[1] = 10;    // below R0
  hw_.adc[2] = 2048;
  hw_.adc[3] = 4095;
  const Lines reply = Send("1 FSR");
  const double f0 = 5.0 * std::pow(2.0, 1.1), f2 = 5.0 * std::pow(2048.0 / 2047, 1.1),
               f3 = 5.0 * std::pow(4094.0, 1.1);
  char expected[160];
  std::snprintf(expected, sizeof(expected), "1 OK %u 2730 10 2048 4095 %.4f 0.0000 %.4f %.4f",
                static_cast<unsigned>(hw_.now_us / 1000), f0, f2, f3);
  EXPECT_EQ(reply, Lines{Frame(expected)});
  EXPECT_EQ(Send("2 FSRCAL index"), Lines{Frame("2 OK index 5.000000 1.100000 20")});
  EXPECT_EQ(Send("3 FSRCAL 4"), Lines{Frame("3 OK 4 5.000000 1.100000 20")});
}

TEST_F(DeviceTest, TriggerPulsesAndCounts) {
  const Lines first = Send("1 TRIG");
  EXPECT_EQ(first, Lines{Frame("1 OK 1 " + std::to_string(hw_.now_us / 1000))});
  EXPECT_TRUE(hw_.trigger);
  testing::RunFor(device_, hw_, 9900);
  EXPECT_TRUE(hw_.trigger);
  testing::RunFor(device_, hw_, 200);
  EXPECT_FALSE(hw_.trigger);  // 10 ms high
  EXPECT_EQ(Send("1 TRIG"), first);  // a retry: no second pulse
  EXPECT_EQ(Send("2 TRIG")[0].substr(0, 7), "2 OK 2 ");
  EXPECT_EQ(hw_.trigger_edges, 2);
}

TEST_F(DeviceTest, StreamsForcesAtTheRate) {
  EXPECT_EQ(Send("1 STREAM 100"), Lines{Frame("1 OK")});
  testing::RunFor(device_, hw_, 1000000, 100);
  const Lines events = hw_.TakeLines();
  EXPECT_EQ(events.size(), 100u);
  for (const std::string& e : events) EXPECT_EQ(e.rfind("0 EVT F ", 0), 0u);
  Send("2 STREAM 0");
  testing::RunFor(device_, hw_, 100000);
  EXPECT_TRUE(hw_.TakeLines().empty());
}

TEST_F(DeviceTest, NextEventHintCoversSteps) {
  Home();
  EXPECT_EQ(device_.MicrosUntilNextEvent(100000), 100000u);  // nothing to do
  Send("2 ROT 10 100 1000");
  const std::uint32_t wait = device_.MicrosUntilNextEvent(100000);
  // The first step of a ramp at 1000 steps/s^2 comes after sqrt(2 / 1000) s.
  EXPECT_NEAR(wait, 44721, 2);
}

}  // namespace
}  // namespace hoikit::firmware
