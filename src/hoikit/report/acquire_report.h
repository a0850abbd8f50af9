// What `hoikit acquire` prints: the progress lines of an acquisition (stderr), the
// summaries of its actions as text or JSON (stdout), and the box's status.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "hoikit/acquire/device_client.h"
#include "hoikit/pipeline/acquire_auto_stage.h"
#include "hoikit/pipeline/acquire_capture_stage.h"
#include "hoikit/pipeline/acquire_device_actions.h"
#include "hoikit/pipeline/acquire_video.h"

namespace hoikit {

// One line per event, e.g. "step 4/20: 54.0 deg, forces thumb 4.012 N, index 1.377 N,
// middle 1.402 N, pinky 1.251 N (1.21 s)".
std::string FormatAcquireProgress(const AcquireProgress& progress);

// {"session", "steps", "steps_captured", "steps_resumed", "complete", "interrupted",
//  "retries", "timeouts", "garbled", "device_errors", "reconnects", "requests",
//  "retriggers", "dropped_frames", "steps_repeated",
//  "motion": {"motions", "homings", "recoveries", "stalls"},
//  "seconds", "seconds_per_step": {"motion", "capture", "forces", "write"}}
nlohmann::json AcquireJson(const AcquireSummary& summary);
void PrintAcquireReport(const AcquireSummary& summary, bool json, FILE* out);

nlohmann::json CalibCaptureJson(const CalibCaptureSummary& summary);
void PrintCalibCaptureReport(const CalibCaptureSummary& summary, bool json, FILE* out);

nlohmann::json SnapshotJson(const SnapshotSummary& summary);
void PrintSnapshotReport(const SnapshotSummary& summary, bool json, FILE* out);

nlohmann::json VideoJson(const VideoSummary& summary);
void PrintVideoReport(const VideoSummary& summary, bool json, FILE* out);

// The box: identity, status, one force reading and the link's counters.
// `t_ms,<sensor>_raw...,<sensor>_n...`, one line per sample.
void PrintForceSamples(const std::vector<std::string>& sensors,
                       const std::vector<FsrReading>& samples, FILE* out);

nlohmann::json DeviceJson(const DeviceState& state);
void PrintDeviceReport(const DeviceState& state, bool json, FILE* out);

}  // namespace hoikit
