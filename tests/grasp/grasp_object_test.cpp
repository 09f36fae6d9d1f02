#include <gtest/gtest.h>

#include "grasp/action.h"

namespace grasptune {
namespace {

TEST(GraspObject, SphereSignedDistance) {
  GraspObject s;
  s.shape = ObjectShape::kSphere;
  s.center = {1, 2, 3};
  s.radius = 0.5;
  EXPECT_NEAR(s.SignedDistance({1, 2, 3}), -0.5, 1e-12);
  EXPECT_NEAR(s.SignedDistance({1, 2, 5}), 1.5, 1e-12);
  EXPECT_NEAR(s.SignedDistance({1.5, 2, 3}), 0, 1e-12);
}

TEST(GraspObject, CylinderSignedDistanceKnownAnswers) {
  GraspObject c;
  c.shape = ObjectShape::kCylinder;
  c.center = {0, 0, 0};
  c.axis = {0, 0, 1};
  c.radius = 1;
  c.half_length = 2;
  EXPECT_NEAR(c.SignedDistance({0, 0, 0}), -1, 1e-12);        // nearest: the wall
  EXPECT_NEAR(c.SignedDistance({0, 0, 1.5}), -0.5, 1e-12);    // nearest: the cap
  EXPECT_NEAR(c.SignedDistance({3, 0, 0}), 2, 1e-12);         // beside the wall
  EXPECT_NEAR(c.SignedDistance({0, 0.5, 5}), 3, 1e-12);       // above the cap
  EXPECT_NEAR(c.SignedDistance({4, 0, 6}), 5, 1e-12);         // off the rim: 3-4-5
}

TEST(GraspObject, TessellationLiesOnSurfaceWithOutwardNormals) {
  for (ObjectShape shape : {ObjectShape::kSphere, ObjectShape::kCylinder}) {
    GraspObject o;
    o.shape = shape;
    o.center = {0.01, -0.02, 0.03};
    o.axis = Eigen::Vector3d(1, 2, 0.5).normalized();
    o.radius = 0.02;
    o.half_length = 0.04;
    const TriangleMesh m = o.Tessellate(24);
    ASSERT_GT(m.num_triangles(), 24);
    for (int v = 0; v < m.num_vertices(); ++v)
      EXPECT_NEAR(o.SignedDistance(m.positions.col(v).cast<double>()), 0, 1e-6) << ObjectShapeToString(shape);
    // Counter-clockwise from outside: each face normal points away from the centre.
    for (int t = 0; t < m.num_triangles(); ++t) {
      const Eigen::Vector3f a = m.positions.col(m.triangles(0, t)), b = m.positions.col(m.triangles(1, t)),
                            c = m.positions.col(m.triangles(2, t));
      const Eigen::Vector3f n = (b - a).cross(c - a);
      if (n.norm() < 1e-12f) continue;  // degenerate sliver at a sphere pole
      const Eigen::Vector3f mid = (a + b + c) / 3;
      // Outward: moving along the normal leaves the object.
      const Eigen::Vector3d out = (mid + 1e-3f * n.normalized()).cast<double>();
      EXPECT_GT(o.SignedDistance(out), o.SignedDistance(mid.cast<double>())) << ObjectShapeToString(shape) << " " << t;
    }
  }
}

}  // namespace
}  // namespace grasptune
