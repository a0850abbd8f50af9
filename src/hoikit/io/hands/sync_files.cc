#include "hoikit/io/hands/sync_files.h"

#include <set>

#include "hoikit/core/atomic_file.h"
#include "hoikit/core/error.h"
#include "hoikit/io/base/csv.h"

namespace hoikit {

FrameTimes ReadTimestampsCsv(const std::filesystem::path& path,
                             const std::string& camera) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"frame", "timestamp"});
  FrameTimes times;
  times.camera = camera;
  std::set<std::int64_t> seen;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    const int frame = table.Int(row, "frame");
    if (!seen.insert(frame).second) {
      ThrowBadInput("frame " + std::to_string(frame) + " is listed twice",
                    table.Where(row, "frame"));
    }
    times.frames.push_back(frame);
    times.t.push_back(table.Double(row, "timestamp"));
  }
  return times;
}

void WriteTimestampsCsv(const std::filesystem::path& path, const FrameTimes& times) {
  CsvWriter writer({"frame", "timestamp"});
  for (std::size_t i = 0; i < times.t.size(); ++i) {
    writer.AddRow({std::to_string(times.frames[i]), FormatDouble(times.t[i])});
  }
  WriteFileAtomic(path, writer.str());
}

std::map<std::string, double> ReadEventsCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"camera", "t"});
  std::map<std::string, double> events;
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    const std::string& camera = table.String(row, "camera");
    if (!events.emplace(camera, table.Double(row, "t")).second) {
      ThrowBadInput("camera '" + camera + "' has two events", table.Where(row, "camera"));
    }
  }
  return events;
}

void WriteEventsCsv(const std::filesystem::path& path,
                    const std::map<std::string, double>& events) {
  CsvWriter writer({"camera", "t"});
  for (const auto& [camera, t] : events) writer.AddRow({camera, FormatDouble(t)});
  WriteFileAtomic(path, writer.str());
}

void WriteMatchesCsv(const std::filesystem::path& path, const SyncResult& result) {
  std::vector<std::string> header = {"row", "t"};
  for (const StreamSync& stream : result.streams) header.push_back(stream.camera);
  CsvWriter writer(header);
  for (std::size_t row = 0; row < result.row_time.size(); ++row) {
    std::vector<std::string> fields = {std::to_string(row),
                                       FormatDouble(result.row_time[row])};
    for (const std::int64_t frame : result.row_frames[row]) {
      fields.push_back(frame == kNoFrame ? "" : std::to_string(frame));
    }
    writer.AddRow(fields);
  }
  WriteFileAtomic(path, writer.str());
}

void WriteOffsetsCsv(const std::filesystem::path& path, const SyncResult& result) {
  CsvWriter writer({"camera", "offset_s", "from_event", "frames", "matched", "dropped",
                    "missing", "out_of_order", "max_mismatch_s", "mean_mismatch_s"});
  for (const StreamSync& s : result.streams) {
    writer.AddRow({s.camera, FormatDouble(s.offset), s.offset_from_event ? "1" : "0",
                   std::to_string(s.num_frames), std::to_string(s.matched),
                   std::to_string(s.dropped), std::to_string(s.missing),
                   std::to_string(s.out_of_order), FormatDouble(s.max_mismatch),
                   FormatDouble(s.mean_mismatch)});
  }
  WriteFileAtomic(path, writer.str());
}

SyncMatches ReadMatchesCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  table.RequireColumns({"row", "t"});
  SyncMatches matches;
  for (const std::string& column : table.header()) {
    if (column != "row" && column != "t") matches.cameras.push_back(column);
  }
  for (std::size_t row = 0; row < table.num_rows(); ++row) {
    matches.row_time.push_back(table.Double(row, "t"));
    std::vector<std::int64_t> frames;
    for (const std::string& camera : matches.cameras) {
      frames.push_back(table.String(row, camera).empty() ? kNoFrame
                                                         : table.Int(row, camera));
    }
    matches.row_frames.push_back(std::move(frames));
  }
  return matches;
}

}  // namespace hoikit
