#include "render/rasterizer.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace grasptune {

namespace {

constexpr int kSubBits = 4;  // vertices snap to 1/16 sample: exact, watertight edges
constexpr int kSub = 1 << kSubBits;
constexpr float kNearM = 1e-3f;
// |fixed-point coordinate| stays below 2^26 so edge products fit in int64.
constexpr float kGuard = float(1 << 26);

struct Edge {
  int64_t step_x, step_y, row;  // value at the current row start
};

// Edge a->b: E(p) = (b-a) x (p-a), positive inside for triangles with positive
// area. Samples exactly on an edge go to one side only, decided by the edge's
// direction (the neighbour sees the same edge reversed): no cracks, no double hits.
Edge SetupEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
  const int64_t dx = bx - ax, dy = by - ay;
  Edge e;
  e.step_x = -dy * kSub;
  e.step_y = dx * kSub;
  e.row = dx * (py - ay) - dy * (px - ax);
  const bool owns_ties = dy < 0 || (dy == 0 && dx > 0);
  if (!owns_ties) e.row -= 1;
  return e;
}

}  // namespace

void SampleBuffer::Reset(int w, int h) {
  width = w;
  height = h;
  inv_depth.assign(size_t(w) * h, 0.f);
  shade.resize(size_t(w) * h);
}

void RasterizeMesh(const TriangleMesh& mesh, const Camera& camera, const RasterOptions& options,
                   VertexScratch& s, SampleBuffer& buffer) {
  GT_CHECK(buffer.width == camera.width && buffer.height == camera.height);
  const int nv = mesh.num_vertices();
  GT_CHECK(mesh.normals.cols() == nv);
  s.x.resize(nv);
  s.y.resize(nv);
  s.inv_depth.resize(nv);
  s.ok.resize(nv);
  if (s.normal.cols() < nv) s.normal.resize(3, nv);
  for (int i = 0; i < nv; ++i) {
    Eigen::Vector3f d = mesh.positions.col(i) - camera.eye;
    float z = -camera.back.dot(d);
    float sx = camera.cx + camera.focal * camera.right.dot(d) / z;
    float sy = camera.cy - camera.focal * camera.up.dot(d) / z;
    float fx = sx * kSub, fy = sy * kSub;
    bool ok = z > kNearM && std::abs(fx) < kGuard && std::abs(fy) < kGuard;
    s.ok[i] = ok;
    s.x[i] = ok ? int32_t(std::lrint(fx)) : 0;
    s.y[i] = ok ? int32_t(std::lrint(fy)) : 0;
    s.inv_depth[i] = ok ? 1.f / z : 0.f;
    const Eigen::Vector3f n = mesh.normals.col(i);
    s.normal.col(i) << camera.right.dot(n), camera.up.dot(n), camera.back.dot(n);
  }

  const float ambient = options.ambient, diffuse = 1.f - options.ambient;
  const int W = buffer.width, H = buffer.height;
  const int nt = mesh.num_triangles();
  for (int t = 0; t < nt; ++t) {
    int i0 = mesh.triangles(0, t), i1 = mesh.triangles(1, t), i2 = mesh.triangles(2, t);
    if (!(s.ok[i0] & s.ok[i1] & s.ok[i2])) continue;
    int64_t x0 = s.x[i0], y0 = s.y[i0], x1 = s.x[i1], y1 = s.y[i1], x2 = s.x[i2], y2 = s.y[i2];
    int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    // With y down, faces counter-clockwise from outside have negative area.
    if (area == 0 || (options.cull_backfaces && area > 0)) continue;
    if (area < 0) {
      std::swap(i1, i2);
      std::swap(x1, x2);
      std::swap(y1, y2);
      area = -area;
    }
    // Sample index range whose centres (16 k + 8) fall inside the bounding box.
    auto first = [](int64_t lo) { return int((lo - kSub / 2 + kSub - 1) >> kSubBits); };
    auto last = [](int64_t hi) { return int((hi - kSub / 2) >> kSubBits); };
    int bx0 = std::max(0, first(std::min({x0, x1, x2})));
    int by0 = std::max(0, first(std::min({y0, y1, y2})));
    int bx1 = std::min(W - 1, last(std::max({x0, x1, x2})));
    int by1 = std::min(H - 1, last(std::max({y0, y1, y2})));
    if (bx0 > bx1 || by0 > by1) continue;

    const int64_t px = int64_t(bx0) * kSub + kSub / 2, py = int64_t(by0) * kSub + kSub / 2;
    Edge e12 = SetupEdge(x1, y1, x2, y2, px, py);  // weight of vertex 0
    Edge e20 = SetupEdge(x2, y2, x0, y0, px, py);  // weight of vertex 1
    Edge e01 = SetupEdge(x0, y0, x1, y1, px, py);  // weight of vertex 2

    // Camera-space normals; the light sits at the eye, so the direction to
    // the light at a sample is minus that sample's viewing ray, whatever its depth.
    const Eigen::Vector3f n0 = s.normal.col(i0);
    const Eigen::Vector3f dn1 = s.normal.col(i1) - n0, dn2 = s.normal.col(i2) - n0;
    const float z0 = s.inv_depth[i0], dz1 = s.inv_depth[i1] - z0, dz2 = s.inv_depth[i2] - z0;
    const float inv_area = 1.f / float(area);
    const float inv_focal = 1.f / camera.focal;
    const float u0 = (float(bx0) + 0.5f - camera.cx) * inv_focal;

    for (int y = by0; y <= by1; ++y) {
      int64_t w0 = e12.row, w1 = e20.row, w2 = e01.row;
      // Viewing ray through the sample: (u, v, -1) in camera axes.
      const float v = (camera.cy - float(y) - 0.5f) * inv_focal;
      float u = u0;
      float* depth_row = &buffer.inv_depth[size_t(y) * W];
      float* shade_row = &buffer.shade[size_t(y) * W];
      for (int x = bx0; x <= bx1;
           ++x, w0 += e12.step_x, w1 += e20.step_x, w2 += e01.step_x, u += inv_focal) {
        if ((w0 | w1 | w2) < 0) continue;
        // Screen-space (affine) barycentrics: exact for 1/depth; for the
        // normal the perspective error is below 1% on millimetre triangles.
        const float b1 = float(w1) * inv_area, b2 = float(w2) * inv_area;
        const float iz = z0 + b1 * dz1 + b2 * dz2;
        if (iz <= depth_row[x]) continue;
        depth_row[x] = iz;
        const Eigen::Vector3f n = n0 + b1 * dn1 + b2 * dn2;
        const float len2 = n.squaredNorm() * (u * u + v * v + 1.f);
        const float dot = n.z() - n.x() * u - n.y() * v;
        const float cosine = len2 > 0 ? std::abs(dot) / std::sqrt(len2) : 0.f;
        shade_row[x] = ambient + diffuse * std::min(cosine, 1.f);
      }
      e12.row += e12.step_y;
      e20.row += e20.step_y;
      e01.row += e01.step_y;
    }
  }
}

GrayImage Resolve(const SampleBuffer& buffer, int ss) {
  GT_CHECK(ss >= 1 && buffer.width % ss == 0 && buffer.height % ss == 0);
  GrayImage out(buffer.width / ss, buffer.height / ss);
  const float scale = 255.f / float(ss * ss);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      float sum = 0;
      for (int j = 0; j < ss; ++j) {
        size_t base = size_t(y * ss + j) * buffer.width + size_t(x) * ss;
        for (int i = 0; i < ss; ++i)
          if (buffer.inv_depth[base + i] > 0) sum += buffer.shade[base + i];
      }
      out.at(x, y) = uint8_t(std::min(255L, std::lrint(sum * scale)));
    }
  }
  return out;
}

}  // namespace grasptune
