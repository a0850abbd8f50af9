// The device client against a fake box on a pseudo-terminal: each fault of
// docs/protocol.md "Reliability" and the handshake's refusals.
#include "hoikit/acquire/device_client.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <thread>

#include "hoikit/acquire/serial_transport.h"
#include "hoikit/acquire/testing/fake_box_device.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using ::testing::HasSubstr;
using testing::FakeBoxDevice;
using testing::FakeBoxOptions;

DeviceClientOptions FastOptions() {
  DeviceClientOptions options;
  options.timeout_s = 0.05;
  options.retries = 3;
  options.reconnect_s = 1.0;
  options.reconnect_interval_s = 0.02;
  return options;
}

DeviceClient ClientFor(const std::string& port,
                       DeviceClientOptions options = FastOptions()) {
  return DeviceClient([port] { return OpenSerialPort(port); }, options);
}

// A client connected to a fake box with the default options.
class ConnectedClient : public ::testing::Test {
 protected:
  void SetUp() override { client.Connect(); }

  FakeBoxDevice box;
  DeviceClient client = ClientFor(box.port());
};

std::string ConnectError(const std::string& port) {
  DeviceClient client = ClientFor(port);
  try {
    client.Connect();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_EQ(e.where().file, port);
    return e.message();
  }
  ADD_FAILURE() << "Connect succeeded on " << port;
  return {};
}

TEST_F(ConnectedClient, HandshakeReadsTheIdentity) {
  EXPECT_EQ(client.identity().protocol, 1);
  EXPECT_EQ(client.identity().serial, "FAKE-0001");
  EXPECT_EQ(client.identity().steps_per_rev, 3200);
  EXPECT_THAT(client.identity().panels, ::testing::ElementsAre("left", "right", "top", "front"));
  EXPECT_THAT(client.identity().sensors,
              ::testing::ElementsAre("thumb", "index", "middle", "pinky"));
  EXPECT_EQ(client.counters().retries, 0);
  EXPECT_EQ(client.counters().garbled, 0);
}

TEST_F(ConnectedClient, GarbledRepliesAreRetriedWithTheSameSeq) {
  client.Home(500);
  client.WaitForMotion(SteadyClock::now(), SteadyClock::now() + std::chrono::seconds(2));
  box.GarbleReplies(2);
  const MotionPlan plan = client.Rotate(160, 500, 5000);
  EXPECT_EQ(plan.target, 160);
  EXPECT_EQ(box.Executed("ROT"), 1);  // the retries were answered from memory
  EXPECT_EQ(client.counters().garbled, 2);
  EXPECT_EQ(client.counters().retries, 2);
  const DeviceStatus status = client.WaitForMotion(
      SteadyClock::now() + std::chrono::seconds(1), SteadyClock::now() + std::chrono::seconds(2));
  EXPECT_EQ(status.position, 160);
  EXPECT_FALSE(status.moving);
}

TEST_F(ConnectedClient, DroppedRepliesTimeOutAndAreRetried) {
  box.DropReplies(2);
  client.SetLight("left", 80);
  EXPECT_EQ(box.light("left"), 80);
  EXPECT_EQ(box.Executed("LIGHT"), 1);
  EXPECT_EQ(client.counters().timeouts, 2);
  EXPECT_EQ(client.counters().retries, 2);
}

TEST_F(ConnectedClient, LostRequestsAreSentAgain) {
  box.IgnoreRequests(1);
  EXPECT_EQ(client.Trigger().index, 1u);
  EXPECT_EQ(box.triggers(), 1);
  EXPECT_EQ(client.counters().timeouts, 1);
}

TEST_F(ConnectedClient, ForcesAreReadInSensorOrder) {
  const FsrReading reading = client.ReadFsr();
  ASSERT_EQ(reading.raw.size(), 4u);
  for (int s = 0; s < 4; ++s) {
    EXPECT_EQ(reading.raw[s], FakeBoxDevice::RawAt(0, s));
    EXPECT_DOUBLE_EQ(reading.force_n[s], FakeBoxDevice::NewtonsAt(0, s));
  }
  const FsrCalibration cal = client.ReadFsrCalibration("index");
  EXPECT_EQ(cal.sensor, "index");
  EXPECT_DOUBLE_EQ(cal.a_n, 2.5);
}

TEST_F(ConnectedClient, StreamsForceSamplesAtTheRate) {
  client.Stream(50);
  const auto start = SteadyClock::now();
  std::vector<std::uint32_t> t_ms;
  while (const auto sample = client.NextForceSample(start + std::chrono::milliseconds(500))) {
    t_ms.push_back(sample->t_ms);
  }
  client.Stream(0);
  // 50 Hz on the box's clock (how many arrive in 0.5 s depends on the machine's load).
  ASSERT_GE(t_ms.size(), 2u);
  for (std::size_t i = 1; i < t_ms.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(t_ms[i] - t_ms[i - 1]), 20.0, 1.0) << i;  // rounding
  }
  EXPECT_EQ(client.Status().position, 0);  // requests still work between events
}

TEST_F(ConnectedClient, DeviceErrorsCarryTheirCode) {
  try {
    client.Rotate(160, 300, 1500);  // before HOME
    FAIL() << "ROT before HOME was accepted";
  } catch (const DeviceError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(DeviceErrorCode::kNotHomed));
    EXPECT_THAT(e.message(), HasSubstr("ROT 160 300 1500"));
  }
  EXPECT_EQ(client.counters().device_errors, 1);
}

TEST_F(ConnectedClient, ASilentDeviceIsReportedAsStoppedAnswering) {
  box.SetSilent(true);
  try {
    client.Status();
    FAIL() << "a silent device answered";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_THAT(e.message(), HasSubstr("stopped answering"));
    EXPECT_THAT(e.message(), HasSubstr("STATUS"));
  }
  // 4 attempts of 50 ms, then reopening the port for 1 s, each reopening saying HELLO
  // until the deadline. How many reopenings fit in that second depends on the machine
  // (at load 10 a pseudo-terminal read can return early, and 100 runs gave up to 6
  // reopenings and a partial last one), so only what holds on any machine is checked:
  // the request's own 4 timeouts, at least one reopening that was not answered, and
  // no reconnection.
  EXPECT_GE(client.counters().timeouts, 4 + 1);
  EXPECT_EQ(client.counters().reconnects, 0);
}

TEST(DeviceClient, ReconnectsThroughARecreatedLinkAndResendsAQuery) {
  testing::TempDir dir;
  FakeBoxOptions options;
  options.link = dir / "box";
  FakeBoxDevice box(options);
  DeviceClient client = ClientFor(box.port());
  client.Connect();
  box.DisconnectAfter(3, 0.2);  // HELLO, ID, then this STATUS
  const DeviceStatus status = client.Status();
  EXPECT_EQ(status.position, 0);
  EXPECT_EQ(client.counters().reconnects, 1);
  EXPECT_EQ(box.Executed("HELLO"), 2);
  EXPECT_EQ(client.port_name(), options.link.string());
}

TEST(DeviceClient, AMotionInterruptedByADisconnectIsNotRepeated) {
  testing::TempDir dir;
  FakeBoxOptions options;
  options.link = dir / "box";
  options.time_scale = 0;
  FakeBoxDevice box(options);
  DeviceClient client = ClientFor(box.port());
  client.Connect();
  client.Home(500);
  client.WaitForMotion(SteadyClock::now(), SteadyClock::now() + std::chrono::seconds(2));
  box.DisconnectAfter(5, 0.1);  // HELLO, ID, HOME, STATUS, then ROT
  EXPECT_THROW(client.Rotate(160, 500, 5000), DeviceReconnected);
  EXPECT_EQ(box.Executed("ROT"), 1);
  EXPECT_EQ(client.Status().position, 160);  // where it went: STATUS tells
  EXPECT_EQ(client.counters().reconnects, 1);
}

TEST_F(ConnectedClient, WaitsForTheEndOfTheMotion) {
  client.Home(500);
  client.WaitForMotion(SteadyClock::now(), SteadyClock::now() + std::chrono::seconds(2));
  const MotionPlan plan = client.Rotate(200, 500, 5000);  // 0.2 + 0.1 s planned
  EXPECT_NEAR(plan.duration_s, 0.5, 0.01);
  const auto start = SteadyClock::now();
  const DeviceStatus status = client.WaitForMotion(
      start + std::chrono::milliseconds(static_cast<int>(plan.duration_s * 1000) + 200),
      start + std::chrono::seconds(3));
  EXPECT_EQ(status.position, 200);
  EXPECT_GE(std::chrono::duration<double>(SteadyClock::now() - start).count(), 0.45);
}

TEST(DeviceClient, RefusesAnotherDevice) {
  FakeBoxOptions options;
  options.identity = "other-box";
  FakeBoxDevice box(options);
  EXPECT_THAT(ConnectError(box.port()), HasSubstr("not a hoikit acquisition box"));
}

TEST(DeviceClient, RefusesAnotherProtocolVersion) {
  FakeBoxOptions options;
  options.protocol = 2;
  FakeBoxDevice box(options);
  EXPECT_THAT(ConnectError(box.port()), HasSubstr("protocol version 2"));
}

// A pseudo-terminal whose other side echoes every byte back, as a loop-back plug or a
// shell with echo on would.
class EchoTerminal {
 public:
  EchoTerminal() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    grantpt(master_);
    unlockpt(master_);
    termios tty{};
    tcgetattr(master_, &tty);
    cfmakeraw(&tty);
    tcsetattr(master_, TCSANOW, &tty);
    path_ = ptsname(master_);
    slave_ = open(path_.c_str(), O_RDWR | O_NOCTTY);
    thread_ = std::thread([this] {
      char chunk[256];
      while (!stop_) {
        pollfd p{master_, POLLIN, 0};
        if (poll(&p, 1, 5) <= 0) continue;
        const ssize_t n = read(master_, chunk, sizeof(chunk));
        if (n > 0 && echo_ && write(master_, chunk, static_cast<std::size_t>(n)) < 0) break;
      }
    });
  }
  ~EchoTerminal() {
    stop_ = true;
    thread_.join();
    close(slave_);
    close(master_);
  }
  const std::string& path() const { return path_; }
  void set_echo(bool echo) { echo_ = echo; }

 private:
  int master_ = -1, slave_ = -1;
  std::string path_;
  std::atomic<bool> stop_{false}, echo_{true};
  std::thread thread_;
};

TEST(DeviceClient, RefusesAPortThatOnlyEchoes) {
  EchoTerminal echo;
  EXPECT_THAT(ConnectError(echo.path()), HasSubstr("not a hoikit device"));
}

TEST(DeviceClient, RefusesASilentPort) {
  EchoTerminal silent;
  silent.set_echo(false);
  EXPECT_THAT(ConnectError(silent.path()), HasSubstr("no answer to HELLO"));
}

TEST(SerialPort, AMissingPathIsAnIoErrorNamingIt) {
  try {
    OpenSerialPort("/nonexistent/ttyUSB9");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_EQ(e.where().file, "/nonexistent/ttyUSB9");
  }
}

TEST(SerialPort, ARegularFileIsNotASerialPort) {
  testing::TempDir dir;
  testing::WriteText(dir / "file", "x");
  EXPECT_THROW(OpenSerialPort((dir / "file").string()), Error);
}

}  // namespace
}  // namespace hoikit
