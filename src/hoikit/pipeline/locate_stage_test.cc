#include "hoikit/pipeline/locate_stage.h"

#include <gtest/gtest.h>

#include <fstream>

#include "hoikit/core/error.h"
#include "hoikit/io/session/session.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {
namespace fs = std::filesystem;

// A minimal session whose box marker map has a malformed third line.
TEST(LocateSession, MalformedMarkerMapNamesFileAndLine) {
  const testing::TempDir temp;
  const fs::path root = temp.path();
  const SessionLayout layout(root);
  SessionSpec spec;
  spec.cameras = {"left"};
  spec.image_width = 640;
  spec.image_height = 480;
  spec.marker_side_m = 0.05;
  spec.num_steps = 1;
  fs::create_directories(layout.MarkersDir());
  WriteSessionSpec(layout.SessionYaml(), spec);
  std::ofstream(layout.BoxMarkers()) << "id,x0,y0,z0,x1,y1,z1,x2,y2,z2,x3,y3,z3\n"
                                     << "0,0,0,0,1,0,0,1,1,0,0,1,0\n"
                                     << "1,0,0,0,1,0,zero,1,1,0,0,1,0\n";
  try {
    LocateSession(root, {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("box.csv:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hoikit
