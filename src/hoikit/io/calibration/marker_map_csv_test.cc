#include "hoikit/io/calibration/marker_map_csv.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <random>

#include "hoikit/testing/errors.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

using testing::ErrorMessage;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

MarkerMap RandomMap(std::mt19937_64& rng, int n, const std::vector<std::string>& parts) {
  std::normal_distribution<double> g;
  MarkerMap map;
  for (int i = 0; i < n; ++i) {
    Marker m;
    m.id = 3 * i + 1;
    if (!parts.empty()) m.part = parts[i % parts.size()];
    const Rigid3d pose(Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized(),
                       Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.2);
    m.corners_in_body = SquareMarkerCorners(0.04 + 0.001 * g(rng), pose);
    EXPECT_TRUE(map.Add(m));
  }
  return map;
}

void ExpectSameMap(const MarkerMap& a, const MarkerMap& b) {
  ASSERT_EQ(a.Ids(), b.Ids());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.markers()[i].part, b.markers()[i].part);
    for (int c = 0; c < 4; ++c) {
      // Bit-exact: the writer prints the shortest text that reads back exactly.
      EXPECT_EQ(a.markers()[i].corners_in_body[c], b.markers()[i].corners_in_body[c]);
    }
  }
}

TEST(MarkerMapCsv, SingleBodyRoundTripIsBitExact) {
  TempDir dir;
  std::mt19937_64 rng(1);
  const MarkerMap map = RandomMap(rng, 80, {});
  WriteMarkerMapCsv(dir / "box.csv", map);
  const std::string text = ReadText(dir / "box.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3");
  ExpectSameMap(ReadMarkerMapCsv(dir / "box.csv"), map);
}

TEST(MarkerMapCsv, MultiPartRoundTrip) {
  TempDir dir;
  std::mt19937_64 rng(2);
  const MarkerMap map = RandomMap(rng, 20, {"thumb", "index", "middle", "pinky"});
  WriteMarkerMapCsv(dir / "fingertips.csv", map);
  const std::string text = ReadText(dir / "fingertips.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "part,id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3");
  const MarkerMap read = ReadMarkerMapCsv(dir / "fingertips.csv");
  ExpectSameMap(read, map);
  EXPECT_EQ(read.Parts(),
            (std::vector<std::string>{"thumb", "index", "middle", "pinky"}));
}

constexpr const char* kHeader = "id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3\n";

TEST(MarkerMapCsv, HandWrittenFileWithCommentsAndBlankLines) {
  TempDir dir;
  WriteText(dir / "m.csv",
            std::string("# box panel 0\n") + kHeader +
                "\n0, -0.02,0.02,0, 0.02,0.02,0, 0.02,-0.02,0, -0.02,-0.02,0\n"
                "  # next panel\n"
                "64,0,0,0,1,0,0,1,1,0,0,1,0\n");
  const MarkerMap map = ReadMarkerMapCsv(dir / "m.csv");
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map.Find(0)->corners_in_body[1], Eigen::Vector3d(0.02, 0.02, 0));
  EXPECT_NEAR(map.Find(0)->Side(), 0.04, 1e-15);
  EXPECT_TRUE(map.Parts().empty());
}

TEST(MarkerMapCsv, MalformedRowsNameFileLineAndField) {
  TempDir dir;
  const auto path = dir / "box.csv";
  const std::string p = path.string();
  const std::string good = "1,0,0,0,1,0,0,1,1,0,0,1,0\n";

  WriteText(path, std::string(kHeader) + good + "2,0,0,0,1,0,0,1,1,0,0,1\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":3: expected 13 fields (as the header), found 12");

  WriteText(path, std::string(kHeader) + good + "\n# c\n2,0,0,0,1,0,0,1,1e,0,0,1,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":5: y2: not a number: '1e'");

  WriteText(path, std::string(kHeader) + good + "3,0,0,0,1,0,0,1,1,0,0,nan,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":3: y3: value is not finite: 'nan'");

  WriteText(path, std::string(kHeader) + good + "1.5,0,0,0,1,0,0,1,1,0,0,1,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":3: id: not an integer: '1.5'");

  WriteText(path, std::string(kHeader) + good + "-4,0,0,0,1,0,0,1,1,0,0,1,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":3: id: marker ids are non-negative, found -4");

  WriteText(path, std::string(kHeader) + good + "2,0,0,0,1,0,0,1,1,0,0,1,0\n" + good);
  EXPECT_EQ(
      ErrorMessage([&] { ReadMarkerMapCsv(path); }),
      p + ":4: id: duplicate marker id 1 (first used on line 2) (hint: every marker of "
          "a map needs its own id)");

  WriteText(path, "id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }), p + ":1: z3: missing column");

  WriteText(path, std::string("# empty\n") + kHeader);
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":2: the marker map has no markers");

  WriteText(path, std::string("part,") + kHeader + "thumb," + good +
                      " ,2,0,0,0,1,0,0,1,1,0,0,1,0\n");
  EXPECT_EQ(
      ErrorMessage([&] { ReadMarkerMapCsv(path); }),
      p + ":3: part: empty part name (hint: every row of a multi-part map names its "
          "part (e.g. thumb))");

  // A part names a frame and a mesh file: a plain name.
  WriteText(path, std::string("part,") + kHeader + "thumb," + good +
                      "thumb tip,2,0,0,0,1,0,0,1,1,0,0,1,0\n");
  EXPECT_EQ(ErrorMessage([&] { ReadMarkerMapCsv(path); }),
            p + ":3: part: part name 'thumb tip' is not a plain name (hint: letters, "
                "digits, _ and -, starting with a letter or _ (e.g. thumb_tip))");

  EXPECT_EQ(
      ErrorMessage([&] { ReadMarkerMapCsv(dir / "none.csv"); }, ErrorKind::kBadInput),
      (dir / "none.csv").string() + ": no such file (hint: check the path)");
}

TEST(MarkerMapCsv, RefusesToWriteNonFiniteCorners) {
  TempDir dir;
  std::mt19937_64 rng(3);
  MarkerMap map = RandomMap(rng, 2, {});
  std::vector<Marker> markers = map.markers();
  markers[1].corners_in_body[2].z() = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorMessage([&] { WriteMarkerMapCsv(dir / "m.csv", MarkerMap(markers)); },
                         ErrorKind::kInternal)
                .find("non-finite corner of marker 4"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.csv"));
}

}  // namespace
}  // namespace hoikit
