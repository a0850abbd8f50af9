// `hoikit device-sim` end to end through its terminal, as a host sees it: the
// handshake, real-time motion against the plan, forces against the box world's
// truth, and each injected fault with the host's recovery (retry with the same SEQ,
// reconnect, HOME after a stall). The simulator runs in a thread of the test.
#include "hoikit/device/device_sim.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

#include "hoikit/device/device_grasp.h"
#include "hoikit/device/device_port.h"
#include "hoikit/device/device_sim_hardware.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using Clock = std::chrono::steady_clock;
using testing::DevicePort;

DeviceSimOptions FastOptions() {
  DeviceSimOptions options;
  options.world.seed = 3;
  options.world.lens.width = 160;
  options.world.lens.height = 120;
  options.start_position = 100;  // HOME takes about 0.4 s
  return options;
}

// The simulator in a thread: started by the constructor, stopped by Stop() or the
// destructor.
class RunningSim {
 public:
  explicit RunningSim(const DeviceSimOptions& options) {
    thread_ = std::thread([this, options] {
      try {
        summary_ = RunDeviceSim(options, stop_, [this](const std::string& port) {
          std::lock_guard<std::mutex> lock(mutex_);
          ports_.push_back(port);
          changed_.notify_all();
        });
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
        changed_.notify_all();
      }
    });
  }
  ~RunningSim() { Stop(); }

  // The n-th terminal's path (0-based), waiting for it.
  std::string Port(std::size_t n = 0) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, std::chrono::seconds(10),
                      [&] { return ports_.size() > n || !error_.empty(); });
    if (!error_.empty()) ADD_FAILURE() << error_;
    return ports_.size() > n ? ports_[n] : std::string();
  }
  const DeviceSimSummary& Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return summary_;
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> ports_;
  std::string error_;
  DeviceSimSummary summary_;
};

// Fields of a reply body ("4 OK 160 733" -> {"4", "OK", "160", "733"}).
std::vector<std::string> Fields(const std::string& body) {
  std::istringstream in(body);
  std::vector<std::string> fields;
  for (std::string f; in >> f;) fields.push_back(f);
  return fields;
}

void Home(DevicePort& port, int seq) {
  ASSERT_EQ(port.Request(seq, "HOME 500").value_or(""), std::to_string(seq) + " OK");
  const auto done = port.WaitForEvent("DONE", 5000);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(Fields(*done)[3], "0");
}

TEST(DeviceSim, ASessionAsTheHostSeesIt) {
  const DeviceSimOptions options = FastOptions();
  RunningSim sim(options);
  DevicePort port(sim.Port());
  EXPECT_EQ(port.Request(1, "HELLO 1").value_or(""), "1 OK hoikit-box 1 0.3.0 SIM-00000003");
  EXPECT_EQ(port.Request(2, "ID").value_or(""),
            "2 OK hoikit-box 1 0.3.0 SIM-00000003 3200 left,right,top,front "
            "thumb,index,middle,pinky");
  EXPECT_EQ(port.Request(3, "ROT 160 300 1500").value_or(""), "3 ERR 8 not homed: HOME first");
  Home(port, 4);

  // Motion in real time: EVT DONE comes the planned 733 ms after the ROT, never
  // sooner. Measured on the device's clock from a STATUS just before the ROT, so the
  // host's own scheduling does not count; typically 1-2 ms over the plan (the
  // request's round trip and the rounding of 733.3), the bound allows for a loaded
  // build machine's scheduling.
  const std::vector<std::string> before = Fields(port.Request(5, "STATUS").value_or(""));
  ASSERT_EQ(before.size(), 7u);
  const Clock::time_point sent = Clock::now();
  EXPECT_EQ(port.Request(6, "ROT 160 300 1500").value_or(""), "6 OK 160 733");
  const std::vector<std::string> moving = Fields(port.Request(60, "STATUS").value_or(""));
  ASSERT_EQ(moving.size(), 7u);
  EXPECT_EQ(moving[3], "1");  // moving
  const auto done = port.WaitForEvent("DONE", 3000);
  const double host_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
  ASSERT_TRUE(done.has_value());
  const std::vector<std::string> done_fields = Fields(*done);
  EXPECT_EQ(done_fields[3], "160");
  const double device_ms = std::stod(done_fields[4]) - std::stod(before[6]);
  EXPECT_GE(device_ms, 733.3 - 1.0);
  EXPECT_LE(device_ms, 733.3 + 100.0);
  std::printf("ROT 160 300 1500 (plan 733.3 ms): EVT DONE %.0f ms after the STATUS before "
              "it on the device's clock, %.1f ms after the ROT on the host's\n",
              device_ms, host_ms);
  const std::vector<std::string> status = Fields(port.Request(7, "STATUS").value_or(""));
  ASSERT_EQ(status.size(), 7u);
  EXPECT_EQ(status[2], "160");  // position
  EXPECT_EQ(status[3], "0");    // not moving
  EXPECT_EQ(status[4], "1");    // homed
  EXPECT_EQ(status[5], "00");   // no faults

  // Forces at 18 degrees, the world's step 1: the truth within the sensor noise.
  const BoxWorld world = MakeBoxWorld(options.world);
  const int readings = 30;
  double mean_error[4] = {};
  for (int i = 0; i < readings; ++i) {
    const std::vector<std::string> fsr = Fields(port.Request(8 + i, "FSR").value_or(""));
    ASSERT_EQ(fsr.size(), 11u);
    for (int f = 0; f < 4; ++f) {
      const double newtons = std::stod(fsr[7 + f]);
      const double error = newtons - world.forces[1].normal_n[f];
      EXPECT_LT(std::fabs(error), 5 * world.options.forces.noise_n) << f;
      mean_error[f] += error / readings;
      // The raw counts give the same newtons through FSRCAL's curve.
      const auto calibration = SimulatedFsrCalibrations()[f];
      EXPECT_NEAR(firmware::CountsToNewtons(calibration,
                                            static_cast<std::uint16_t>(std::stoi(fsr[3 + f]))),
                  newtons, 5e-5);
    }
  }
  for (int f = 0; f < 4; ++f) {
    EXPECT_LT(std::fabs(mean_error[f]), 4 * world.options.forces.noise_n / std::sqrt(readings));
  }
  EXPECT_EQ(port.Request(50, "FSRCAL thumb").value_or(""), "50 OK thumb 5.000000 1.100000 20");

  // A trigger is recorded with where the gripper was.
  EXPECT_EQ(Fields(port.Request(51, "TRIG").value_or("")).at(2), "1");
  const DeviceSimSummary& summary = sim.Stop();
  ASSERT_EQ(summary.triggers.size(), 1u);
  EXPECT_EQ(summary.triggers[0].device_position, 160);
  EXPECT_NEAR(summary.triggers[0].angle_rad, 2 * std::numbers::pi / 20, 1e-12);
  EXPECT_EQ(summary.triggers[0].world_step, 1);
  EXPECT_EQ(summary.device.rotations, 1u);
  EXPECT_EQ(summary.device.homings, 1u);
  EXPECT_EQ(port.resends, 0);
}

TEST(DeviceSim, GarbledAndDroppedRepliesAreRetriedWithoutDoubleMotion) {
  DeviceSimOptions options = FastOptions();
  options.faults.garble_rate = 0.3;
  options.faults.drop_rate = 0.2;
  RunningSim sim(options);
  DevicePort port(sim.Port());
  ASSERT_TRUE(port.Request(1, "HELLO 1", 100, 20).has_value());
  ASSERT_EQ(port.Request(2, "HOME 500", 100, 20).value_or(""), "2 OK");
  ASSERT_TRUE(port.WaitForEvent("DONE", 5000).has_value());
  for (int i = 0; i < 4; ++i) {
    const int seq = 3 + i;
    ASSERT_EQ(port.Request(seq, "ROT 40 500 5000", 100, 20).value_or(""),
              std::to_string(seq) + " OK " + std::to_string(40 * (i + 1)) + " 179");
    ASSERT_TRUE(port.WaitForEvent("DONE", 3000).has_value());
  }
  const std::vector<std::string> status =
      Fields(port.Request(7, "STATUS", 100, 20).value_or(""));
  ASSERT_EQ(status.size(), 7u);
  EXPECT_EQ(status[2], "160");  // four rotations of 40, each made once
  const DeviceSimSummary& summary = sim.Stop();
  EXPECT_EQ(summary.device.rotations, 4u);
  EXPECT_GT(summary.link.garbled + summary.link.dropped, 0u);
  EXPECT_GT(summary.device.replays, 0u);  // the retries got the remembered replies
  // Every replay answered a resend (a resent HELLO is executed again instead).
  EXPECT_LE(static_cast<int>(summary.device.replays), port.resends);
  std::printf("faults: %llu garbled, %llu dropped of %llu replies; %d resends, %u replays\n",
              static_cast<unsigned long long>(summary.link.garbled),
              static_cast<unsigned long long>(summary.link.dropped),
              static_cast<unsigned long long>(summary.link.replies), port.resends,
              summary.device.replays);
}

TEST(DeviceSim, DisconnectHangsUpAndReopensAtTheLink) {
  hoikit::testing::TempDir dir;
  DeviceSimOptions options = FastOptions();
  options.disconnect_after = 3;
  options.link = (dir.path() / "box").string();
  RunningSim sim(options);
  const std::string first = sim.Port(0);
  EXPECT_EQ(std::filesystem::read_symlink(options.link).string(), first);
  {
    DevicePort port(options.link);
    ASSERT_TRUE(port.Request(1, "HELLO 1").has_value());
    ASSERT_TRUE(port.Request(2, "HOME 500").has_value());
    // Request 3 is executed, its reply never comes: the port hangs up.
    EXPECT_FALSE(port.Request(3, "LIGHT all 80", 250, 1).has_value());
    EXPECT_TRUE(port.hung_up());
  }
  // A new pty is opened; the kernel may give it the number the closed one had.
  const std::string second = sim.Port(1);
  EXPECT_EQ(std::filesystem::read_symlink(options.link).string(), second);
  DevicePort port(options.link);
  ASSERT_TRUE(port.Request(1, "HELLO 1").has_value());
  // The device went on while nobody listened: HOME finished.
  std::vector<std::string> status;
  for (int seq = 2; seq < 40; ++seq) {
    status = Fields(port.Request(seq, "STATUS").value_or(""));
    if (status.size() == 7 && status[3] == "0") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(status.size(), 7u);
  EXPECT_EQ(status[2], "0");
  EXPECT_EQ(status[4], "1");
  const DeviceSimSummary& summary = sim.Stop();
  EXPECT_EQ(summary.disconnects, 1);
  EXPECT_EQ(summary.ports.size(), 2u);
  EXPECT_FALSE(std::filesystem::is_symlink(options.link));  // removed at the end
}

TEST(DeviceSim, StallNeedsHomeAndLatencyDelaysReplies) {
  DeviceSimOptions options = FastOptions();
  options.stall_at_rotation = 1;
  options.faults.latency_ms = 40;
  RunningSim sim(options);
  DevicePort port(sim.Port());
  const Clock::time_point sent = Clock::now();
  ASSERT_TRUE(port.Request(1, "HELLO 1", 500).has_value());
  const double hello_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
  EXPECT_GE(hello_ms, 40.0);
  Home(port, 2);
  ASSERT_EQ(port.Request(3, "ROT 160 300 1500", 500).value_or(""), "3 OK 160 733");
  const auto done = port.WaitForEvent("DONE", 3000);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(Fields(*done)[3], "80");  // half-way
  const std::vector<std::string> status = Fields(port.Request(4, "STATUS", 500).value_or(""));
  ASSERT_EQ(status.size(), 7u);
  EXPECT_EQ(status[2], "80");
  EXPECT_EQ(status[5], "01");  // stall
  EXPECT_EQ(port.Request(5, "ROT 80 300 1500", 500).value_or(""),
            "5 ERR 6 fault: see STATUS; HOME clears it");
  Home(port, 6);
  EXPECT_EQ(port.Request(7, "ROT 160 300 1500", 500).value_or(""), "7 OK 160 733");
  ASSERT_TRUE(port.WaitForEvent("DONE", 3000).has_value());
  const DeviceSimSummary& summary = sim.Stop();
  EXPECT_EQ(summary.stalls, 1u);
  EXPECT_EQ(summary.final_position, 160);
}

}  // namespace
}  // namespace hoikit
