#include "render/rasterizer.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "util/error.h"

namespace grasptune {

namespace {

constexpr int kSubBits = 4;  // vertices snap to 1/16 sample: exact, watertight edges
constexpr int kSub = 1 << kSubBits;
constexpr float kNearM = 1e-3f;
// |fixed-point coordinate| stays below 2^26 so edge products fit in int64.
constexpr float kGuard = float(1 << 26);
// Triangles whose vertex box spans at most this (fixed point, = 128 samples)
// have edge values below 2^23 everywhere in their box: float holds them
// exactly, so the vectorisable float kernel decides coverage exactly as the
// int64 one does.
constexpr int64_t kSmallSpan = 2048;
// Samples per SIMD step in the small-triangle kernel (8 floats = one AVX register).
constexpr int kChunk = 8;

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

// Everything a triangle needs in the sample loop. Weights: vertex 1 gets
// e20 / area, vertex 2 gets e01 / area (screen-space, affine barycentrics:
// exact for 1/depth; for the normal the perspective error is below 1% on
// millimetre triangles).
struct Triangle {
  int bx0, by0, bx1, by1;  // sample box, clipped to the raster
  Edge e12, e20, e01;
  float inv_area;
  float z0, dz1, dz2;             // 1/depth
  float n0[3], dn1[3], dn2[3];    // camera-space normal
};

// 1/sqrt(x) for x > 0 to float precision, without libm so the loop
// vectorises (std::sqrt keeps errno semantics under default flags).
inline float InvSqrt(float x) {
  float y = std::bit_cast<float>(0x5f375a86u - (std::bit_cast<uint32_t>(x) >> 1));
  y = y * (1.5f - 0.5f * x * y * y);
  y = y * (1.5f - 0.5f * x * y * y);
  y = y * (1.5f - 0.5f * x * y * y);
  return y;
}

// Lambert with the light at the eye: the direction to the light at a sample
// is minus its viewing ray (u, v, -1), whatever the depth, so
// cos = |n . (-u, -v, 1)| / (|n| |(u, v, 1)|).
inline float Shade(const Triangle& t, float b1, float b2, float u, float v, float ambient,
                   float diffuse) {
  const float nx = t.n0[0] + b1 * t.dn1[0] + b2 * t.dn2[0];
  const float ny = t.n0[1] + b1 * t.dn1[1] + b2 * t.dn2[1];
  const float nz = t.n0[2] + b1 * t.dn1[2] + b2 * t.dn2[2];
  const float len2 = (nx * nx + ny * ny + nz * nz) * (u * u + v * v + 1.f);
  // No clamps: |cos| <= 1 up to rounding, and Resolve saturates at 255.
  const float cosine = std::abs(nz - nx * u - ny * v) * InvSqrt(len2 + 1e-30f);
  return ambient + diffuse * cosine;
}

// pass ? a : b as bit operations: without AVX-512 masks, GCC only vectorises the
// kernel when the selection is not a conditional.
inline float Select(bool pass, float a, float b) {
  const uint32_t mask = 0u - uint32_t(pass);
  return std::bit_cast<float>((std::bit_cast<uint32_t>(a) & mask) |
                              (std::bit_cast<uint32_t>(b) & ~mask));
}

// Small triangles (nearly all of a hand): branch-free rows in float, which
// the compiler turns into SIMD; every sample of the box is evaluated and the
// result kept only where inside and nearer.
void DrawSmall(const Triangle& t, const Camera& cam, float ambient, float diffuse,
               SampleBuffer& buf) {
  const float inv_focal = 1.f / cam.focal;
  const float u0 = (float(t.bx0) + 0.5f - cam.cx) * inv_focal;
  const float a0 = float(t.e12.step_x), a1 = float(t.e20.step_x), a2 = float(t.e01.step_x);
  const int n = t.bx1 - t.bx0 + 1;
  int64_t r0 = t.e12.row, r1 = t.e20.row, r2 = t.e01.row;
  for (int y = t.by0; y <= t.by1; ++y, r0 += t.e12.step_y, r1 += t.e20.step_y, r2 += t.e01.step_y) {
    const float v = (cam.cy - float(y) - 0.5f) * inv_focal;
    const float w0r = float(r0), w1r = float(r1), w2r = float(r2);
    float* __restrict depth = &buf.inv_depth[size_t(y) * buf.width + t.bx0];
    float* __restrict shade = &buf.shade[size_t(y) * buf.width + t.bx0];
    // Whole chunks of kChunk: the tail lanes past the box are masked off and
    // rewrite what they read (the buffer is padded at its end).
    for (int k0 = 0; k0 < n; k0 += kChunk) {
      for (int j = 0; j < kChunk; ++j) {
        const int k = k0 + j;
        const float fk = float(k);
        const float w0 = w0r + a0 * fk, w1 = w1r + a1 * fk, w2 = w2r + a2 * fk;
        const float b1 = w1 * t.inv_area, b2 = w2 * t.inv_area;
        const float iz = t.z0 + b1 * t.dz1 + b2 * t.dz2;
        // Integer tests on float bits (the edge values are exact integers,
        // never -0; depths are >= 0, where bit order is value order): float
        // comparisons may trap, and GCC keeps them out of SIMD without AVX-512.
        const uint32_t signs =
            std::bit_cast<uint32_t>(w0) | std::bit_cast<uint32_t>(w1) | std::bit_cast<uint32_t>(w2);
        const bool pass = (k < n) & ((signs >> 31) == 0) &
                          (std::bit_cast<int32_t>(iz) > std::bit_cast<int32_t>(depth[k]));
        const float s = Shade(t, b1, b2, u0 + fk * inv_focal, v, ambient, diffuse);
        depth[k] = Select(pass, iz, depth[k]);
        shade[k] = Select(pass, s, shade[k]);
      }
    }
  }
}

// Any triangle: exact int64 edge values, a branch per sample.
void DrawLarge(const Triangle& t, const Camera& cam, float ambient, float diffuse,
               SampleBuffer& buf) {
  const float inv_focal = 1.f / cam.focal;
  Edge e12 = t.e12, e20 = t.e20, e01 = t.e01;
  for (int y = t.by0; y <= t.by1; ++y) {
    int64_t w0 = e12.row, w1 = e20.row, w2 = e01.row;
    const float v = (cam.cy - float(y) - 0.5f) * inv_focal;
    float* depth = &buf.inv_depth[size_t(y) * buf.width];
    float* shade = &buf.shade[size_t(y) * buf.width];
    for (int x = t.bx0; x <= t.bx1; ++x, w0 += e12.step_x, w1 += e20.step_x, w2 += e01.step_x) {
      if ((w0 | w1 | w2) < 0) continue;
      const float b1 = float(w1) * t.inv_area, b2 = float(w2) * t.inv_area;
      const float iz = t.z0 + b1 * t.dz1 + b2 * t.dz2;
      if (iz <= depth[x]) continue;
      depth[x] = iz;
      const float u = (float(x) + 0.5f - cam.cx) * inv_focal;
      shade[x] = Shade(t, b1, b2, u, v, ambient, diffuse);
    }
    e12.row += e12.step_y;
    e20.row += e20.step_y;
    e01.row += e01.step_y;
  }
}

void ProjectVertices(const TriangleMesh& mesh, const Camera& camera, VertexScratch& s) {
  const int nv = mesh.num_vertices();
  GT_CHECK(mesh.normals.cols() == nv);
  s.x.resize(nv);
  s.y.resize(nv);
  s.inv_depth.resize(nv);
  s.ok.resize(nv);
  if (s.normal.cols() < nv) s.normal.resize(3, nv);
  for (int i = 0; i < nv; ++i) {
    const Eigen::Vector3f d = mesh.positions.col(i) - camera.eye;
    const float z = -camera.back.dot(d);
    const float fx = (camera.cx + camera.focal * camera.right.dot(d) / z) * kSub;
    const float fy = (camera.cy - camera.focal * camera.up.dot(d) / z) * kSub;
    const bool ok = z > kNearM && std::abs(fx) < kGuard && std::abs(fy) < kGuard;
    s.ok[i] = ok;
    s.x[i] = ok ? int32_t(std::lrint(fx)) : 0;
    s.y[i] = ok ? int32_t(std::lrint(fy)) : 0;
    s.inv_depth[i] = ok ? 1.f / z : 0.f;
    const Eigen::Vector3f n = mesh.normals.col(i);
    s.normal.col(i) << camera.right.dot(n), camera.up.dot(n), camera.back.dot(n);
  }
}

}  // namespace

void SampleBuffer::Reset(int w, int h) {
  if (w != width || h != height) {
    width = w;
    height = h;
    inv_depth.assign(size_t(w) * h + kChunk, 0.f);
    shade.assign(size_t(w) * h + kChunk, 0.f);
  } else if (x0 <= x1) {
    for (int y = y0; y <= y1; ++y) {
      std::fill_n(&inv_depth[size_t(y) * w + x0], x1 - x0 + 1, 0.f);
      std::fill_n(&shade[size_t(y) * w + x0], x1 - x0 + 1, 0.f);
    }
  }
  x0 = y0 = 0;
  x1 = y1 = -1;
}

void RasterizeMesh(const TriangleMesh& mesh, const Camera& camera, const RasterOptions& options,
                   VertexScratch& s, SampleBuffer& buffer) {
  GT_CHECK(buffer.width == camera.width && buffer.height == camera.height);
  ProjectVertices(mesh, camera, s);
  const float ambient = options.ambient, diffuse = 1.f - options.ambient;
  const int W = buffer.width, H = buffer.height;
  const int nt = mesh.num_triangles();
  for (int k = 0; k < nt; ++k) {
    int i0 = mesh.triangles(0, k), i1 = mesh.triangles(1, k), i2 = mesh.triangles(2, k);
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
    const int64_t lx = std::min({x0, x1, x2}), hx = std::max({x0, x1, x2});
    const int64_t ly = std::min({y0, y1, y2}), hy = std::max({y0, y1, y2});
    // Sample indices whose centres (16 k + 8) fall inside the vertex box.
    auto first = [](int64_t lo) { return int((lo - kSub / 2 + kSub - 1) >> kSubBits); };
    auto last = [](int64_t hi) { return int((hi - kSub / 2) >> kSubBits); };
    Triangle t;
    t.bx0 = std::max(0, first(lx));
    t.by0 = std::max(0, first(ly));
    t.bx1 = std::min(W - 1, last(hx));
    t.by1 = std::min(H - 1, last(hy));
    if (t.bx0 > t.bx1 || t.by0 > t.by1) continue;

    const int64_t px = int64_t(t.bx0) * kSub + kSub / 2, py = int64_t(t.by0) * kSub + kSub / 2;
    t.e12 = SetupEdge(x1, y1, x2, y2, px, py);
    t.e20 = SetupEdge(x2, y2, x0, y0, px, py);
    t.e01 = SetupEdge(x0, y0, x1, y1, px, py);
    t.inv_area = 1.f / float(area);
    t.z0 = s.inv_depth[i0];
    t.dz1 = s.inv_depth[i1] - t.z0;
    t.dz2 = s.inv_depth[i2] - t.z0;
    for (int c = 0; c < 3; ++c) {
      t.n0[c] = s.normal(c, i0);
      t.dn1[c] = s.normal(c, i1) - t.n0[c];
      t.dn2[c] = s.normal(c, i2) - t.n0[c];
    }
    if (hx - lx <= kSmallSpan && hy - ly <= kSmallSpan)
      DrawSmall(t, camera, ambient, diffuse, buffer);
    else
      DrawLarge(t, camera, ambient, diffuse, buffer);
    if (buffer.x0 > buffer.x1) {
      buffer.x0 = t.bx0, buffer.y0 = t.by0, buffer.x1 = t.bx1, buffer.y1 = t.by1;
    } else {
      buffer.x0 = std::min(buffer.x0, t.bx0);
      buffer.y0 = std::min(buffer.y0, t.by0);
      buffer.x1 = std::max(buffer.x1, t.bx1);
      buffer.y1 = std::max(buffer.y1, t.by1);
    }
  }
}

GrayImage Resolve(const SampleBuffer& buffer, int ss, float gain, int background) {
  GT_CHECK(ss >= 1 && buffer.width % ss == 0 && buffer.height % ss == 0);
  GT_CHECK(background >= 0 && background <= 255 && gain >= 0);
  GrayImage out(buffer.width / ss, buffer.height / ss);
  if (background > 0) std::fill(out.pixels.begin(), out.pixels.end(), uint8_t(background));
  if (buffer.x0 > buffer.x1) return out;
  const bool plain = gain == 1 && background == 0;  // the plain render's arithmetic, unchanged
  const float scale = 255.f / float(ss * ss), shade_scale = scale * gain;
  const float per_sample_background = float(background) / float(ss * ss);
  const int px0 = buffer.x0 / ss, px1 = buffer.x1 / ss;
  for (int y = buffer.y0 / ss; y <= buffer.y1 / ss; ++y) {
    for (int x = px0; x <= px1; ++x) {
      float sum = 0;
      int uncovered = 0;
      for (int j = 0; j < ss; ++j) {
        const size_t at = size_t(y * ss + j) * buffer.width + size_t(x) * ss;
        const float* row = &buffer.shade[at];
        const float* depth = &buffer.inv_depth[at];
        for (int i = 0; i < ss; ++i) sum += row[i], uncovered += depth[i] > 0 ? 0 : 1;
      }
      const float level = plain ? sum * scale + 0.5f : sum * shade_scale + float(uncovered) * per_sample_background + 0.5f;
      out.at(x, y) = uint8_t(std::min(255, int(level)));
    }
  }
  return out;
}

}  // namespace grasptune
