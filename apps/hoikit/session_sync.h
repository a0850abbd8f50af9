// Shared by `hoikit sync` and `hoikit hands triangulate`: the timestamp streams of a
// session (timestamps/<camera>.csv, in rig order when a rig is given) and their
// synchronisation, with its check against a synthetic session's ground truth.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hoikit/io/hands/sync_files.h"
#include "hoikit/sync/synchronise.h"

namespace hoikit::cli {

// Reads SESSION/timestamps/*.csv (order: `camera_order` first, then by name) and, when
// present, SESSION/sync/events.csv; synchronises to `reference` (a camera name, empty
// = the first). Throws hoikit::Error when there are no timestamp files.
SyncResult SynchroniseSession(const std::filesystem::path& session,
                              const std::vector<std::string>& camera_order,
                              const std::string& reference, const SyncOptions& options,
                              const std::filesystem::path& events_path);

// JSON summary of a synchronisation; with the session's ground truth (if any) also
// the offset errors and the true time between matched frames.
nlohmann::json SyncJson(const SyncResult& result, const std::filesystem::path& session,
                        const SyncOptions& options);

}  // namespace hoikit::cli
