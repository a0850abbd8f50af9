// Tests of the files `hoikit track` writes: contacts CSV, PLY meshes, MeshLab project.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "hoikit/core/error.h"
#include "hoikit/io/base/ply_writer.h"
#include "hoikit/io/tracking/contacts_csv.h"
#include "hoikit/io/tracking/meshlab_project.h"
#include "hoikit/testing/temp_dir.h"

namespace hoikit {
namespace {

TEST(ContactsCsv, RoundTripsExactly) {
  const testing::TempDir dir;
  const auto path = dir / "contacts.csv";
  std::vector<ContactRow> rows(2);
  rows[0] = {0, "thumb", {0.1, -1e-5, 0.025}, {0, 0, 1}, 3};
  rows[1] = {4, "index", {1.0 / 3, 0.2, -0.025}, {0, 0.6, -0.8}, 1};
  WriteContactsCsv(path, rows);
  const std::vector<ContactRow> back = ReadContactsCsv(path);
  ASSERT_EQ(back.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].step, rows[i].step);
    EXPECT_EQ(back[i].finger, rows[i].finger);
    EXPECT_EQ(back[i].point_in_object, rows[i].point_in_object);
    EXPECT_EQ(back[i].normal_in_object, rows[i].normal_in_object);
    EXPECT_EQ(back[i].num_cameras, rows[i].num_cameras);
  }
}

TEST(ContactsCsv, RefusesNaNAndRepeats) {
  const testing::TempDir dir;
  const auto path = dir / "contacts.csv";
  std::vector<ContactRow> rows(1);
  rows[0].finger = "thumb";
  rows[0].point_in_object.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WriteContactsCsv(path, rows), Error);
  rows[0].point_in_object.x() = 0;
  rows.push_back(rows[0]);
  EXPECT_THROW(WriteContactsCsv(path, rows), Error);
  {
    std::ofstream out(path);
    out << "step,finger,px,py,pz,nx,ny,nz\n0,thumb,0,0,0,0,0,1\n0,thumb,0,0,0,0,0,1\n";
  }
  try {
    ReadContactsCsv(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(FormatError(e).find(":3:"), std::string::npos) << FormatError(e);
  }
}

TEST(PlyWriter, CuboidIsClosedWithOutwardFaces) {
  const PlyMesh mesh = CuboidPlyMesh({-1, -2, -3}, {1, 2, 3});
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.faces.size(), 12u);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]], b = mesh.vertices[f[1]],
                          c = mesh.vertices[f[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    EXPECT_GT(normal.dot((a + b + c) / 3), 0.0);  // outward from the centre
  }
  const testing::TempDir dir;
  const auto path = dir / "box.ply";
  WritePlyAscii(path, mesh);
  const std::string text = testing::ReadText(path);
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(text.find("element vertex 8\n"), std::string::npos);
  EXPECT_NE(text.find("element face 12\n"), std::string::npos);
  EXPECT_NE(text.find("end_header\n-1 -2 -3\n"), std::string::npos);
}

TEST(MeshLabProject, WritesMeshLabsDocumentWithRowMajorMatrices) {
  MeshLabLayer layer;
  layer.label = "step_000 <object>";
  layer.filename = "meshes/object.ply";
  layer.world_from_mesh = Rigid3d(Eigen::Quaterniond::Identity(), {0.5, -0.25, 2});
  MeshLabLayer hidden = layer;
  hidden.visible = false;
  const std::string xml = MeshLabProjectXml({layer, hidden});
  EXPECT_EQ(xml.rfind("<!DOCTYPE MeshLabDocument>\n<MeshLabProject>\n <MeshGroup>\n", 0),
            0u);
  EXPECT_NE(xml.find("label=\"step_000 &lt;object&gt;\" filename=\"meshes/object.ply\" "
                     "visible=\"1\" idInFile=\"-1\">"),
            std::string::npos);
  EXPECT_NE(xml.find("visible=\"0\""), std::string::npos);
  EXPECT_NE(xml.find("<MLMatrix44>\n1 0 0 0.5 \n0 1 0 -0.25 \n0 0 1 2 \n0 0 0 1 \n"
                     "</MLMatrix44>"),
            std::string::npos);
  EXPECT_NE(xml.find("</MeshGroup>\n <RasterGroup/>\n</MeshLabProject>\n"),
            std::string::npos);
  Rigid3d bad;
  bad.translation.x() = std::numeric_limits<double>::infinity();
  layer.world_from_mesh = bad;
  EXPECT_THROW(MeshLabProjectXml({layer}), Error);
}

}  // namespace
}  // namespace hoikit
