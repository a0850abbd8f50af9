// Files of the synchronisation stage (docs/formats.md "Synchronisation"):
//
//   timestamps/<camera>.csv   frame,timestamp          seconds, the camera's clock
//   sync/events.csv           camera,t                 a shared event (flash, clap)
//                                                      in each camera's clock
//   sync/matches.csv          row,t,<camera>...        t: reference clock, seconds;
//                                                      a camera's frame or empty
//   sync/offsets.csv          camera,offset_s,...      the estimated offsets and stats
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hoikit/sync/sync_matches.h"
#include "hoikit/sync/synchronise.h"

namespace hoikit {

// Reads frame,timestamp rows (errors name file, line and column; a frame listed twice
// is Error(kBadInput)). Order is kept; Synchronise sorts and counts.
FrameTimes ReadTimestampsCsv(const std::filesystem::path& path,
                             const std::string& camera);
void WriteTimestampsCsv(const std::filesystem::path& path, const FrameTimes& times);

// camera -> event time (seconds, that camera's clock).
std::map<std::string, double> ReadEventsCsv(const std::filesystem::path& path);
void WriteEventsCsv(const std::filesystem::path& path,
                    const std::map<std::string, double>& events);

// The matched rows and per-camera statistics of a SyncResult.
void WriteMatchesCsv(const std::filesystem::path& path, const SyncResult& result);
void WriteOffsetsCsv(const std::filesystem::path& path, const SyncResult& result);

SyncMatches ReadMatchesCsv(const std::filesystem::path& path);

}  // namespace hoikit
