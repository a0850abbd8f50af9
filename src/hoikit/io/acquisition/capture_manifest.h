// The record of an automatic acquisition: capture/manifest.jsonl (docs/acquisition.md).
// The first line describes the acquisition; each further line is one step that is
// complete on disk (its images renamed into capture/step_NNN/, its forces read). The
// file is rewritten atomically after each step, before the next motion, so it never
// lists a step whose files are not all there; `hoikit acquire auto --resume` goes on
// after its last step.
//
//   {"format":"hoikit-capture","format_version":1,"steps":20,"steps_per_rev":3200,
//    "cameras":["left","right","top","front"],"sensors":["thumb","index","middle","pinky"],
//    "device_serial":"ESP32-7C9EBD0A1B2C","device_firmware":"0.3.0",
//    "max_velocity":300,"accel":1500,"fsr_samples":5}
//   {"step":0,"position":0,"rotation_rad":0,"trigger":1,"device_t_ms":10422,
//    "time":"2025-03-01T10:15:02.125Z","retriggers":0,
//    "force_n":[4.01,1.37,1.40,1.25],"raw":[2210.4,1320,1355.2,1301.8]}
//
// Positions are motor steps (0 = home), rotation in radians about the pronation axis,
// forces in newtons (each the mean of fsr_samples readings), raw in mean ADC counts.
// `trigger`, `device_t_ms` and `time` (host UTC, ISO 8601) are when the step was
// taken; every other value of a step is the same in an interrupted and resumed
// acquisition as in an uninterrupted one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hoikit {

struct CaptureManifestHeader {
  int steps = 0;          // steps planned, 0 .. steps-1, over one revolution
  int steps_per_rev = 0;  // the device's motor steps per gripper revolution
  std::vector<std::string> cameras;
  std::vector<std::string> sensors;
  std::string device_serial;
  std::string device_firmware;
  int max_velocity = 0;  // steps/s
  int accel = 0;         // steps/s^2
  int fsr_samples = 0;   // FSR readings averaged per step
};

struct CaptureStepRecord {
  int step = 0;
  std::int64_t position = 0;   // motor steps at the trigger
  double rotation_rad = 0.0;   // 2 pi position / steps_per_rev
  std::uint32_t trigger = 0;   // the device's trigger count of the frames kept
  std::uint32_t device_t_ms = 0;
  std::string time;            // host UTC, ISO 8601 with milliseconds
  int retriggers = 0;          // triggers fired again for dropped frames
  std::vector<double> force_n;  // per sensor, newtons
  std::vector<double> raw;      // per sensor, mean ADC counts
};

struct CaptureManifest {
  CaptureManifestHeader header;
  std::vector<CaptureStepRecord> steps;  // in capture order, each step once
};

// Writes atomically. Asserts one force and one raw value per sensor.
void WriteCaptureManifest(const std::filesystem::path& path,
                          const CaptureManifest& manifest);
// Reads and checks. Errors (kBadInput) name the file, line and key: a line that is not
// a JSON object, a missing or mistyped key, another format or version, a step out of
// range or listed twice, a force list whose length is not the sensors'.
CaptureManifest ReadCaptureManifest(const std::filesystem::path& path);

}  // namespace hoikit
