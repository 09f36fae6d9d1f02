#pragma once
// Small synthetic meshes with known projections, for renderer tests.
#include <cmath>
#include <numbers>

#include "hand/mesh.h"

namespace grasptune::testing {

// Axis-aligned rectangle in the plane z = z0, counter-clockwise seen from +z,
// every normal set to `normal`.
inline TriangleMesh Rectangle(float x0, float y0, float x1, float y1, float z0,
                              Eigen::Vector3f normal = Eigen::Vector3f::UnitZ()) {
  TriangleMesh m;
  m.positions.resize(3, 4);
  m.positions << x0, x1, x1, x0,  //
      y0, y0, y1, y1,             //
      z0, z0, z0, z0;
  m.normals = normal.normalized().replicate(1, 4);
  m.triangles.resize(3, 2);
  m.triangles << 0, 0, 1, 2, 2, 3;
  return m;
}

// A regular grid of n x n cells over [x0,x1] x [y0,y1] at z0, each cell split
// along alternating diagonals: many shared edges and vertices for crack tests.
inline TriangleMesh Grid(float x0, float y0, float x1, float y1, float z0, int n) {
  TriangleMesh m;
  const int side = n + 1;
  m.positions.resize(3, side * side);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      m.positions.col(j * side + i) << x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n, z0;
  m.normals = Eigen::Vector3f::UnitZ().replicate(1, side * side);
  m.triangles.resize(3, 2 * n * n);
  int t = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * side + i, b = a + 1, c = a + side + 1, d = a + side;
      if ((i + j) % 2) {
        m.triangles.col(t++) << a, b, c;
        m.triangles.col(t++) << a, c, d;
      } else {
        m.triangles.col(t++) << a, b, d;
        m.triangles.col(t++) << b, c, d;
      }
    }
  return m;
}

// UV sphere with radial normals, outward counter-clockwise winding.
inline TriangleMesh Sphere(Eigen::Vector3f centre, float radius, int rings = 48, int segments = 96) {
  TriangleMesh m;
  const int nv = (rings + 1) * segments;
  m.positions.resize(3, nv);
  m.normals.resize(3, nv);
  for (int r = 0; r <= rings; ++r) {
    double theta = std::numbers::pi * r / rings;  // from +y down to -y
    for (int s = 0; s < segments; ++s) {
      double phi = 2 * std::numbers::pi * s / segments;
      Eigen::Vector3f n(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::sin(phi)));
      m.normals.col(r * segments + s) = n;
      m.positions.col(r * segments + s) = centre + radius * n;
    }
  }
  m.triangles.resize(3, 2 * rings * segments);
  int t = 0;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      int a = r * segments + s, b = r * segments + (s + 1) % segments;
      int c = a + segments, d = b + segments;
      m.triangles.col(t++) << a, c, b;
      m.triangles.col(t++) << b, c, d;
    }
  return m;
}

}  // namespace grasptune::testing
