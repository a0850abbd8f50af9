// The interactive menu of `hoikit acquire` through a pseudo-terminal: the program runs
// on the slave side of forkpty() as an operator would run it, the test types the
// choices and reads the screen, and a fake box (acquire/testing/fake_box_device.h)
// answers on a second pseudo-terminal. Every menu action is chosen once. The program is
// $HOIKIT_BIN (set by CTest).
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "hoikit/acquire/testing/fake_box_device.h"
#include "hoikit/io/acquisition/capture_manifest.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;

class Terminal {
 public:
  explicit Terminal(const std::vector<std::string>& argv) {
    pid_ = forkpty(&master_, nullptr, nullptr, nullptr);
    if (pid_ == 0) {
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Terminal() {
    if (pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(master_);
  }

  // Reads until `text` appears after what earlier calls consumed; fails after
  // `timeout_s`. Returns what was read up to and including it.
  std::string Expect(const std::string& text, double timeout_s = 30) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(timeout_s);
    for (;;) {
      const std::size_t at = screen_.find(text, consumed_);
      if (at != std::string::npos) {
        std::string seen = screen_.substr(consumed_, at + text.size() - consumed_);
        consumed_ = at + text.size();
        return seen;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ADD_FAILURE() << "timed out waiting for `" << text << "`; the screen since:\n"
                      << screen_.substr(consumed_);
        return {};
      }
      pollfd p{master_, POLLIN, 0};
      if (poll(&p, 1, 50) > 0) {
        char chunk[4096];
        const ssize_t n = read(master_, chunk, sizeof(chunk));
        if (n > 0) screen_.append(chunk, static_cast<std::size_t>(n));
      }
    }
  }
  void Type(const std::string& line) {
    const std::string text = line + "\n";
    ASSERT_EQ(write(master_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  // Types `line` at the next prompt (after `prompt`).
  void Answer(const std::string& prompt, const std::string& line) {
    Expect(prompt);
    Expect("> ");
    Type(line);
  }
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  int master_ = -1;
  pid_t pid_ = -1;
  std::string screen_;
  std::size_t consumed_ = 0;
};

TEST(AcquireMenu, EveryActionThroughAPseudoTerminal) {
  const char* hoikit = std::getenv("HOIKIT_BIN");
  ASSERT_NE(hoikit, nullptr) << "HOIKIT_BIN is not set";
  testing::TempDir dir;
  testing::FakeBoxOptions options;
  options.time_scale = 0.05;
  testing::FakeBoxDevice box(options);
  const fs::path session = dir / "menu_session";
  Terminal t({hoikit, "acquire", "--port", box.port(), "--cameras", "sim", "--width", "320",
              "--height", "180", "--timeout-ms", "100", "menu", "--out", session.string()});

  t.Answer("0  quit", "8");  // status
  EXPECT_THAT(t.Expect("raw ADC"), ::testing::HasSubstr("box FAKE-0001"));

  t.Answer("choice", "3");  // light
  t.Answer("panel", "left");
  t.Answer("percent", "40");
  t.Expect("light left: 40 %");
  EXPECT_EQ(box.light("left"), 40);

  t.Answer("choice", "4");  // rotate (homes first)
  t.Answer("motor steps", "160");
  t.Expect("position 160 steps");
  EXPECT_EQ(box.position(), 160);

  t.Answer("choice", "5");  // home
  t.Expect("position 0 steps");
  EXPECT_EQ(box.position(), 0);

  t.Answer("choice", "1");  // snapshot
  t.Expect("snapshot ");
  EXPECT_TRUE(fs::exists(session / "snapshots" / "snap_000" / "front.png"));

  t.Answer("choice", "2");  // video start
  t.Answer("frames per second", "5");
  t.Expect("recording");
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  t.Answer("choice", "3");  // refused while recording
  t.Expect("stop it first");
  t.Answer("choice", "2");  // video stop
  EXPECT_THAT(t.Expect("fps"), ::testing::HasSubstr("video "));
  EXPECT_TRUE(fs::exists(session / "video" / "take_000" / "timestamps" / "left.csv"));

  const fs::path other = dir / "menu_session_2";
  t.Answer("choice", "9");  // session folder
  t.Answer("session folder", other.string());
  t.Expect("session: " + other.string());

  t.Answer("choice", "7");  // calibration capture
  t.Answer("views", "2");
  t.Answer("replace", "n");
  t.Expect("Calibration capture: 2 views");
  EXPECT_TRUE(fs::exists(other / "calib" / "top" / "001.png"));

  t.Answer("choice", "6");  // automatic acquisition
  t.Answer("steps over a revolution", "4");
  t.Answer("max velocity", "500");
  t.Answer("resume", "n");
  t.Expect("step 4/4:");
  t.Expect("acquire: ");
  EXPECT_EQ(ReadCaptureManifest(other / "capture" / "manifest.jsonl").steps.size(), 4u);

  t.Answer("choice", "42");
  t.Expect("no such choice: 42");
  t.Answer("choice", "4");
  t.Answer("motor steps", "many");
  t.Expect("not a whole number");

  t.Answer("choice", "0");
  t.Expect("bye");
  EXPECT_EQ(t.Wait(), 0);
}

}  // namespace
}  // namespace hoikit
