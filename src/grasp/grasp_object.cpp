// Geometry of the grasped objects: exact signed distances (used for contact)
// and a triangle mesh (used only to render the object).
#include <algorithm>
#include <cmath>

#include "grasp/action.h"
#include "util/error.h"

namespace grasptune {

double GraspObject::SignedDistance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - center;
  if (shape == ObjectShape::kSphere) return d.norm() - radius;
  // Flat-capped cylinder: distance to the radial wall and to the caps, combined
  // exactly (inside: the larger, outside: Euclidean distance to the rim).
  const double h = d.dot(axis);
  const double rad = (d - h * axis).norm();
  const double dr = rad - radius, dh = std::abs(h) - half_length;
  if (dr <= 0 && dh <= 0) return std::max(dr, dh);
  return std::hypot(std::max(dr, 0.0), std::max(dh, 0.0));
}

namespace {

// Two unit vectors completing `a` to a right-handed orthonormal frame.
void Basis(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  u = a.unitOrthogonal();
  v = a.cross(u);
}

int AddVertex(TriangleMesh& m, int& n, const Eigen::Vector3d& p, const Eigen::Vector3d& normal) {
  m.positions.col(n) = p.cast<float>();
  m.normals.col(n) = normal.normalized().cast<float>();
  return n++;
}

}  // namespace

TriangleMesh GraspObject::Tessellate(int segments) const {
  if (segments < 3) Fail("object tessellation needs at least 3 segments, got {}", segments);
  TriangleMesh m;
  std::vector<Eigen::Vector3i> tris;
  int n = 0;
  Eigen::Vector3d u, v;
  Basis(axis.normalized(), u, v);
  const Eigen::Vector3d a = u.cross(v);
  if (shape == ObjectShape::kSphere) {
    const int rings = std::max(2, segments / 2);
    m.positions.resize(3, (rings + 1) * (segments + 1));
    m.normals.resize(3, m.positions.cols());
    for (int i = 0; i <= rings; ++i) {
      const double th = M_PI * i / rings;
      for (int j = 0; j <= segments; ++j) {
        const double ph = 2 * M_PI * j / segments;
        const Eigen::Vector3d dir = std::cos(th) * a + std::sin(th) * (std::cos(ph) * u + std::sin(ph) * v);
        AddVertex(m, n, center + radius * dir, dir);
      }
    }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        const int p0 = i * (segments + 1) + j, p1 = p0 + 1, q0 = p0 + segments + 1, q1 = q0 + 1;
        // Counter-clockwise seen from outside: polar angle grows away from +a.
        tris.emplace_back(p0, q0, q1);
        tris.emplace_back(p0, q1, p1);
      }
  } else {
    // Side wall (own normals) plus two caps with flat normals.
    m.positions.resize(3, 4 * (segments + 1) + 2);
    m.normals.resize(3, m.positions.cols());
    const int side = n;
    for (int j = 0; j <= segments; ++j) {
      const double ph = 2 * M_PI * j / segments;
      const Eigen::Vector3d dir = std::cos(ph) * u + std::sin(ph) * v;
      AddVertex(m, n, center - half_length * a + radius * dir, dir);
      AddVertex(m, n, center + half_length * a + radius * dir, dir);
    }
    for (int j = 0; j < segments; ++j) {
      const int b0 = side + 2 * j, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
      tris.emplace_back(b0, b1, t1);
      tris.emplace_back(b0, t1, t0);
    }
    for (int cap = 0; cap < 2; ++cap) {
      const double sgn = cap == 0 ? -1 : 1;
      const int c = AddVertex(m, n, center + sgn * half_length * a, sgn * a);
      const int ring = n;
      for (int j = 0; j <= segments; ++j) {
        const double ph = 2 * M_PI * j / segments;
        AddVertex(m, n, center + sgn * half_length * a + radius * (std::cos(ph) * u + std::sin(ph) * v), sgn * a);
      }
      for (int j = 0; j < segments; ++j) {
        if (cap == 1) tris.emplace_back(c, ring + j, ring + j + 1);
        else tris.emplace_back(c, ring + j + 1, ring + j);
      }
    }
  }
  m.positions.conservativeResize(3, n);
  m.normals.conservativeResize(3, n);
  m.triangles.resize(3, Eigen::Index(tris.size()));
  for (size_t i = 0; i < tris.size(); ++i) m.triangles.col(Eigen::Index(i)) = tris[i];
  return m;
}

}  // namespace grasptune
