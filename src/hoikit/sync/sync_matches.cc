#include "hoikit/sync/sync_matches.h"

namespace hoikit {

SyncMatches ToMatches(const SyncResult& result) {
  SyncMatches matches;
  for (const StreamSync& s : result.streams) matches.cameras.push_back(s.camera);
  matches.row_time = result.row_time;
  matches.row_frames = result.row_frames;
  return matches;
}

}  // namespace hoikit
