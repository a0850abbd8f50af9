#include "hoikit/handfit/contact.h"

#include <gtest/gtest.h>

#include <map>

#include "hoikit/handfit/hand_fit.h"
#include "hoikit/testing/errors.h"
#include "hoikit/testing/hand_fit_scene.h"
#include "hoikit/testing/meshes.h"

namespace hoikit {
namespace {

// A sphere of radius r about `centre`: the octahedron subdivided `levels` times,
// vertices pushed onto the sphere (orientation kept: outward).
TriangleMesh Sphere(double r, const Eigen::Vector3d& centre, int levels) {
  TriangleMesh mesh = testing::Octahedron(1.0);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    std::vector<Eigen::Vector3d> vertices;
    for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
      vertices.push_back(mesh.vertices.col(v));
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      vertices.push_back(0.5 * (vertices[a] + vertices[b]));
      return middle[key] = static_cast<int>(vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> faces;
    for (Eigen::Index f = 0; f < mesh.faces.cols(); ++f) {
      const int a = mesh.faces(0, f), b = mesh.faces(1, f), c = mesh.faces(2, f);
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      faces.push_back({a, ab, ca});
      faces.push_back({ab, b, bc});
      faces.push_back({ca, bc, c});
      faces.push_back({ab, bc, ca});
    }
    mesh.vertices.resize(3, vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) mesh.vertices.col(v) = vertices[v];
    mesh.faces.resize(3, faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f) mesh.faces.col(f) = faces[f];
  }
  for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v) {
    mesh.vertices.col(v) = centre + r * mesh.vertices.col(v).normalized();
  }
  return mesh;
}

// Eq. 11 on a sphere: a point 3 mm inside is 3 mm deep (to the chord's sagitta), one
// outside is 0; Eq. 10's pairs: within 1 cm attract, farther not.
TEST(Contact, PenetrationDepthAndAttractionOnASphere) {
  const TriangleMesh sphere = Sphere(0.05, Eigen::Vector3d::Zero(), 4);
  const ObjectSurface object =
      PlaceObjectSurface(sphere, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::Matrix3Xd points(3, 3);
  points.col(0) = Eigen::Vector3d(0, 0, 0.047);   // inside, below the apex vertex
  points.col(1) = Eigen::Vector3d(0, 0, -0.055);  // outside, 5 mm
  points.col(2) = Eigen::Vector3d(0.065, 0, 0);   // outside, 15 mm
  const std::vector<ContactPair> pairs = FindContactPairs(points, object, 0.02, 0.01);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_NEAR(PenetrationSum(points, pairs), 0.003, 1e-9);
  EXPECT_TRUE(pairs[0].attract);
  EXPECT_TRUE(pairs[1].attract);
  EXPECT_FALSE(pairs[2].attract);
  EXPECT_TRUE(FindContactPairs(points, object, 0.001, 0.001).empty());
}

// The fingertip contacts: the closest point on the triangles (not the nearest vertex)
// and the outward gradient, for tips within the radius only.
TEST(Contact, FingertipContactsAreOnTheSurfaceWithinTheRadius) {
  const TriangleMesh sphere = Sphere(0.03, Eigen::Vector3d::Zero(), 3);
  const ObjectSurface object =
      PlaceObjectSurface(sphere, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::Matrix3Xd hand = Eigen::Matrix3Xd::Zero(3, 6);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 2.0, 3.0).normalized();
  hand.col(1) = 0.032 * direction;                                // 2 mm out
  hand.col(3) = 0.0285 * Eigen::Vector3d(0.0, 1.0, 1.0).normalized();  // inside
  hand.col(5) = 0.036 * Eigen::Vector3d::UnitX();                // 6 mm out
  const std::array<int, kMeshTips> tips = {1, 3, 5, 0, 0};
  const std::vector<TipContact> contacts = FindTipContacts(hand, tips, object, 0.004);
  ASSERT_EQ(contacts.size(), 2u);  // the 6 mm tip and the hand's centre are too far
  for (const TipContact& c : contacts) {
    const Eigen::Vector3d tip = hand.col(c.hand_vertex);
    EXPECT_NEAR(DistanceToSurface(sphere, tip), (tip - c.surface_point).norm(), 1e-12);
    // On a fine sphere the gradient is nearly radial and points out.
    EXPECT_GT(c.surface_normal.dot(c.surface_point.normalized()), 0.99);
    EXPECT_NEAR(c.surface_normal.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(contacts[0].hand_vertex, 1);
  EXPECT_GT(contacts[0].surface_normal.dot(hand.col(1) - contacts[0].surface_point), 0.0);
  EXPECT_EQ(contacts[1].hand_vertex, 3);
  EXPECT_LT(contacts[1].surface_normal.dot(hand.col(3) - contacts[1].surface_point), 0.0);
  // A surface without faces has no fingertip contacts.
  ObjectSurface no_faces = object;
  no_faces.faces.resize(3, 0);
  EXPECT_TRUE(FindTipContacts(hand, tips, no_faces, 0.004).empty());
}

// A flat 2 cm x 2 cm patch of hand surface 1 mm behind a flat object surface: the
// penetration volume is its area x 1 mm, 400 mm^3; in front of it, none.
TEST(Contact, PenetrationVolumeOfAFlatPatch) {
  ObjectSurface plane;  // z = 0, normal +z, 1 mm grid over 4 cm x 4 cm
  const int n = 41;
  plane.vertices.resize(3, n * n);
  plane.normals = Eigen::Matrix3Xd::Zero(3, n * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      plane.vertices.col(i * n + j) =
          Eigen::Vector3d(-0.02 + 0.001 * i, -0.02 + 0.001 * j, 0.0);
      plane.normals(2, i * n + j) = 1.0;
    }
  }
  const int m = 11;  // hand patch: 2 mm grid over 2 cm x 2 cm
  Eigen::Matrix3Xd hand(3, m * m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      hand.col(i * m + j) = Eigen::Vector3d(-0.01 + 0.002 * i, -0.01 + 0.002 * j, -0.001);
  Eigen::Matrix3Xi faces(3, 2 * (m - 1) * (m - 1));
  int f = 0;
  for (int i = 0; i + 1 < m; ++i) {
    for (int j = 0; j + 1 < m; ++j) {
      faces.col(f++) = Eigen::Vector3i(i * m + j, (i + 1) * m + j, (i + 1) * m + j + 1);
      faces.col(f++) = Eigen::Vector3i(i * m + j, (i + 1) * m + j + 1, i * m + j + 1);
    }
  }
  EXPECT_NEAR(PenetrationVolume(hand, faces, plane, 0.01), 4e-7, 1e-12);
  hand.row(2).setConstant(0.001);
  EXPECT_EQ(PenetrationVolume(hand, faces, plane, 0.01), 0.0);
}

TEST(Contact, AnOpenObjectMeshIsRejected) {
  TriangleMesh open = testing::Octahedron(0.05);
  open.faces = open.faces.leftCols(open.faces.cols() - 1).eval();
  const std::string message = testing::ErrorMessage([&] {
    PlaceObjectSurface(open, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  });
  EXPECT_NE(message.find("not closed"), std::string::npos) << message;
}

// The hand's keypoints say its fingertips are 4 mm inside a ball; with the object the
// fit (Eq. 5) pushes them out: Eq. 11's sum drops to a fraction of the fit without it.
TEST(Contact, PenetrationTermPushesTheHandOut) {
  testing::HandFitSceneOptions so;
  so.num_frames = 3;
  so.noise_px = 0.5;
  so.noise_3d_m = 0.001;
  const testing::HandFitScene scene = testing::MakeHandFitScene(so);
  // A ball whose surface lies 4 mm inside the middle fingertip of every frame.
  std::vector<std::optional<ObjectSurface>> objects;
  const PosedHandMesh& first = scene.true_meshes[0];
  const Eigen::Vector3d tip = first.keypoints[12];
  const Eigen::Vector3d centre = tip + 0.031 * (first.keypoints[0] - tip).normalized();
  const TriangleMesh ball = Sphere(0.035, centre, 4);
  for (std::size_t f = 0; f < scene.frames.size(); ++f) {
    objects.push_back(
        PlaceObjectSurface(ball, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()));
  }
  HandFitOptions options;
  options.estimate_shape = false;
  options.fixed_shape = scene.shape;
  options.contact_rounds = 0;  // measured, not enforced
  const HandFit without =
      FitHandSequence(scene.model, scene.cameras, scene.frames, options, objects);
  options.contact_rounds = 3;
  const HandFit with =
      FitHandSequence(scene.model, scene.cameras, scene.frames, options, objects);
  double p_without = 0.0, p_with = 0.0;
  for (std::size_t f = 0; f < scene.frames.size(); ++f) {
    p_without += without.frames[f]->penetration_m;
    p_with += with.frames[f]->penetration_m;
  }
  EXPECT_GT(p_without, 0.01);  // several vertices millimetres deep
  EXPECT_LT(p_with, 0.2 * p_without) << p_with << " vs " << p_without;
}

}  // namespace
}  // namespace hoikit
