// No writer ever puts NaN or infinity in a file (DESIGN.md "Errors": failures carry a
// reason, never NaN). Property over the writers of io/ and io/base: with a finite value
// the writer succeeds; with NaN, +inf or -inf in the same place it refuses with a
// hoikit::Error and leaves no file, or writes a file without a "nan", "inf" or "null"
// token (nlohmann writes NaN as null).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <ostream>
#include <limits>
#include <string>
#include <vector>

#include "hoikit/core/atomic_file.h"
#include "hoikit/io/base/csv.h"
#include "hoikit/io/base/file_storage.h"
#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/base/whole_file.h"
#include "hoikit/io/calibration/corners_csv.h"
#include "hoikit/io/hands/keypoints_jsonl.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

namespace fs = std::filesystem;
using Writer = std::function<void(const fs::path& path, double value)>;

struct WriterCase {
  std::string name;
  std::string extension;
  Writer write;  // writes a small valid document with `value` in one number's place
};

void PrintTo(const WriterCase& writer, std::ostream* os) { *os << writer.name; }

KeypointFrame OneHandFrame() {
  KeypointFrame frame;
  frame.frame = 3;
  frame.camera = "cam00";
  frame.t = 0.1;
  frame.hands.emplace_back();
  for (Keypoint2D& k : frame.hands[0].keypoints) k = {{320.0, 240.0}, 0.9};
  frame.hands[0].score = 0.95;
  return frame;
}

std::vector<WriterCase> Writers() {
  return {
      {"marker_corners_csv", ".csv",
       [](const fs::path& p, double v) {
         WriteMarkerCornersCsv(p, {{7, 0, {v, 2.0}}, {7, 1, {3.0, 4.0}}});
       }},
      {"board_corners_csv", ".csv",
       [](const fs::path& p, double v) { WriteBoardCornersCsv(p, {{0, {1.0, v}}}); }},
      {"csv_writer_format_double", ".csv",
       [](const fs::path& p, double v) {
         CsvWriter csv({"x"});
         csv.AddRow({FormatDouble(v)});
         WriteFileAtomic(p, csv.str());
       }},
      {"ply_vertex", ".ply",
       [](const fs::path& p, double v) {
         WritePlyAscii(p, {{{0, 0, 0}, {1, 0, 0}, {0, v, 0}}, {{0, 1, 2}}, ""});
       }},
      {"yaml_double", ".yaml",
       [](const fs::path& p, double v) {
         YamlWriter yaml(p);
         yaml.Double("mass_kg", v);
         yaml.Commit();
       }},
      {"yaml_matrix", ".yaml",
       [](const fs::path& p, double v) {
         YamlWriter yaml(p);
         Eigen::MatrixXd m = Eigen::MatrixXd::Identity(3, 3);
         m(1, 2) = v;
         yaml.Matrix("camera_matrix", m);
         yaml.Commit();
       }},
      {"keypoints_jsonl_pixel", ".jsonl",
       [](const fs::path& p, double v) {
         KeypointFrame frame = OneHandFrame();
         frame.hands[0].keypoints[5].pixel.x() = v;
         WriteKeypointsJsonl(p, {frame});
       }},
      {"keypoints_jsonl_time", ".jsonl",
       [](const fs::path& p, double v) {
         KeypointFrame frame = OneHandFrame();
         frame.t = v;
         WriteKeypointsJsonl(p, {frame});
       }},
      {"keypoints_jsonl_world", ".jsonl",
       [](const fs::path& p, double v) {
         KeypointFrame frame = OneHandFrame();
         frame.hands[0].world.emplace();
         frame.hands[0].world->fill(Eigen::Vector3d(0.01, 0.02, 0.03));
         (*frame.hands[0].world)[20].z() = v;
         WriteKeypointsJsonl(p, {frame});
       }},
  };
}

bool HasNonFiniteToken(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* token : {"nan", "inf", "null"}) {
    if (text.find(token) != std::string::npos) return true;
  }
  return false;
}

class NonFiniteWriters : public ::testing::TestWithParam<WriterCase> {};

TEST_P(NonFiniteWriters, RefuseOrWriteNoNonFiniteToken) {
  const WriterCase& writer = GetParam();
  testing::TempDir dir;
  const fs::path good = dir / ("good" + writer.extension);
  ASSERT_NO_THROW(writer.write(good, 1.5));
  ASSERT_TRUE(fs::exists(good));
  EXPECT_FALSE(HasNonFiniteToken(ReadWholeFile(good)));
  for (const double value : {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
    const fs::path path = dir / ("bad" + writer.extension);
    fs::remove(path);
    try {
      writer.write(path, value);
    } catch (const Error&) {
      EXPECT_FALSE(fs::exists(path)) << value << ": refused, but a file was left";
      continue;
    }
    ASSERT_TRUE(fs::exists(path)) << value;
    EXPECT_FALSE(HasNonFiniteToken(ReadWholeFile(path)))
        << value << " written as: " << ReadWholeFile(path);
  }
}

INSTANTIATE_TEST_SUITE_P(Io, NonFiniteWriters, ::testing::ValuesIn(Writers()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hoikit
