#include "hand/mesh.h"

#include <Eigen/Geometry>

namespace grasptune {

void ComputeVertexNormals(TriangleMesh& mesh) {
  const int nv = mesh.num_vertices();
  mesh.normals.setZero(3, nv);
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const Eigen::Vector3i tri = mesh.triangles.col(t);
    const Eigen::Vector3f a = mesh.positions.col(tri[0]);
    // The unnormalised cross product is twice the area, which gives the
    // area weighting for free.
    const Eigen::Vector3f n = (mesh.positions.col(tri[1]) - a).cross(mesh.positions.col(tri[2]) - a);
    for (int k = 0; k < 3; ++k) mesh.normals.col(tri[k]) += n;
  }
  for (int v = 0; v < nv; ++v) {
    const float len = mesh.normals.col(v).norm();
    // Isolated vertices get an arbitrary but unit normal so shading stays finite.
    if (len > 0) mesh.normals.col(v) /= len;
    else mesh.normals.col(v) = Eigen::Vector3f::UnitZ();
  }
}

}  // namespace grasptune
