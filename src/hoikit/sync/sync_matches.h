// The matched rows of a synchronisation as later stages use them: one row per moment,
// the reference clock's time and each camera's frame (kNoFrame where it has none).
// `sync/matches.csv` holds exactly this (io/hands/sync_files.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hoikit/sync/synchronise.h"

namespace hoikit {

struct SyncMatches {
  std::vector<std::string> cameras;  // column order
  std::vector<double> row_time;      // seconds, reference clock
  std::vector<std::vector<std::int64_t>> row_frames;  // [row][camera], kNoFrame where empty
};

// The rows of a synchronisation result, cameras in its stream order.
SyncMatches ToMatches(const SyncResult& result);

}  // namespace hoikit
