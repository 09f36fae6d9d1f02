#pragma once
// A triangle mesh in metres (the glTF armature frame: Y up, fingers -Y, palm
// faces -X, thumb towards -Z).
#include <Eigen/Core>
#include <vector>

namespace grasptune {

struct TriangleMesh {
  Eigen::Matrix3Xf positions;  // 3 x V
  Eigen::Matrix3Xf normals;    // 3 x V, unit length
  Eigen::Matrix3Xi triangles;  // 3 x T, counter-clockwise seen from outside
  int num_vertices() const { return static_cast<int>(positions.cols()); }
  int num_triangles() const { return static_cast<int>(triangles.cols()); }
};

// Area-weighted vertex normals from the triangles.
void ComputeVertexNormals(TriangleMesh& mesh);

}  // namespace grasptune
