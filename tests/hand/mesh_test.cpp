#include "hand/mesh.h"

#include <gtest/gtest.h>

namespace grasptune {
namespace {

// A unit cube's corner normals must point along the corner diagonal.
TEST(Mesh, VertexNormalsOfCubePointOutwards) {
  TriangleMesh m;
  m.positions.resize(3, 8);
  for (int i = 0; i < 8; ++i) m.positions.col(i) = Eigen::Vector3f(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Two counter-clockwise triangles per face, seen from outside.
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.triangles.resize(3, 12);
  for (int t = 0; t < 12; ++t) m.triangles.col(t) = Eigen::Vector3i(f[t][0], f[t][1], f[t][2]);
  ComputeVertexNormals(m);
  const Eigen::Vector3f centre(0.5f, 0.5f, 0.5f);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(m.normals.col(i).norm(), 1.0f, 1e-6f);
    const Eigen::Vector3f out = (m.positions.col(i) - centre).normalized();
    EXPECT_GT(m.normals.col(i).dot(out), 0.9f) << "vertex " << i;
  }
}

TEST(Mesh, IsolatedVertexGetsUnitNormal) {
  TriangleMesh m;
  m.positions = Eigen::Matrix3Xf::Zero(3, 1);
  m.triangles.resize(3, 0);
  ComputeVertexNormals(m);
  EXPECT_NEAR(m.normals.col(0).norm(), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace grasptune
