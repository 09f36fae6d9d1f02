#include "features/integer_gram.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "features/projection_kernel.h"
#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {

namespace {

// Two loops without branches, so that both vectorise: the range first (so
// that the conversion to int is defined), then the levels.
int EightBitRow(const float* __restrict row, Eigen::Index p, uint8_t* __restrict out) {
  unsigned outside = 0;
  for (Eigen::Index c = 0; c < p; ++c) outside |= unsigned(!(row[c] >= 0.0f)) | unsigned(!(row[c] <= 1.0f));
  if (outside) return 0;
  unsigned off_level = 0;
  for (Eigen::Index c = 0; c < p; ++c) {
    const int k = int(row[c] * 255.0f + 0.5f);
    off_level |= unsigned(row[c] != float(k) * (1.0f / 255.0f)) & unsigned(row[c] != float(k) / 255.0f);
    out[c] = uint8_t(k);
  }
  return off_level == 0;
}

}  // namespace

bool EightBitLevels(const Eigen::Ref<const RowMatrixXf>& images, std::vector<uint8_t>* bytes, int threads) {
  constexpr Eigen::Index kRows = 32;
  const Eigen::Index n = images.rows(), p = images.cols();
  if (n == 0) return true;
  // Float images usually fail on their first row: find out before the n x p
  // bytes are allocated, then stop every block at the first row that fails.
  std::vector<uint8_t> first(static_cast<size_t>(p));
  if (!EightBitRow(images.row(0).data(), p, first.data())) return false;
  bytes->resize(size_t(n * p));
  std::atomic<bool> off_level{false};
  ParallelFor(long((n + kRows - 1) / kRows), threads, [&](long b) {
    for (Eigen::Index r = b * kRows; r < std::min(n, (b + 1) * kRows); ++r) {
      if (off_level.load(std::memory_order_relaxed)) return;
      if (!EightBitRow(images.row(r).data(), p, bytes->data() + r * p)) off_level.store(true);
    }
  });
  return !off_level.load();
}

Eigen::VectorXf ColumnMeansOfBytes(const uint8_t* images, int n, int pixels, int threads) {
  GT_CHECK(n > 0 && n < (1 << 24) && pixels > 0);  // n * 255 < 2^32
  constexpr int kColumns = 1024;
  Eigen::VectorXf mean(pixels);
  ParallelFor((pixels + kColumns - 1) / kColumns, threads, [&](long b) {
    const int c0 = int(b) * kColumns, cols = std::min(kColumns, pixels - c0);
    uint32_t sum[kColumns] = {};
    for (int i = 0; i < n; ++i) {
      const uint8_t* x = images + size_t(i) * pixels + c0;
      for (int c = 0; c < cols; ++c) sum[c] += x[c];
    }
    for (int c = 0; c < cols; ++c) mean[c0 + c] = float(double(sum[c]) / (255.0 * n));
  });
  return mean;
}

Eigen::MatrixXd CentredGramOfBytes(const uint8_t* images, int n, int pixels, const Eigen::VectorXf& mean,
                                   int threads, Int16Kernel kernel) {
  GT_CHECK(n >= 0 && pixels > 0 && pixels <= kMaxGramPixels && mean.size() == pixels);
  constexpr int kGroups = 5, kBlock = kGroups * kProjectionGroup;  // 30 images play the basis
  const int chunks = (pixels + kProjectionChunk - 1) / kProjectionChunk;
  // The centring terms in byte units, each a sum in pixel order.
  Eigen::VectorXd m = 255.0 * mean.cast<double>();
  const double s = m.squaredNorm();
  Eigen::VectorXd r(n);
  ParallelFor(n, threads, [&](long i) {
    // Eight running sums (pixels q = 8t + l), added in a fixed order after:
    // independent chains that vectorise, and the same bytes on every run.
    const uint8_t* x = images + size_t(i) * pixels;
    double part[8] = {};
    int q = 0;
    for (; q + 8 <= pixels; q += 8)
      for (int l = 0; l < 8; ++l) part[l] += double(x[q + l]) * m[q + l];
    for (int l = 0; q + l < pixels; ++l) part[l] += double(x[q + l]) * m[q + l];
    r[i] = ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
  });
  Eigen::MatrixXd g(n, n);
  struct Scratch {
    std::vector<int16_t> packed;
    std::vector<int32_t> sums;
  };
  std::vector<Scratch> scratch(size_t(std::max(threads > 0 ? threads : omp_get_max_threads(), 1)));
  const long blocks = (n + kBlock - 1) / kBlock;
  ParallelFor(blocks, threads, [&](long b) {
    Scratch& own = scratch[size_t(omp_get_thread_num())];
    const int j0 = int(b) * kBlock, nj = std::min(kBlock, n - j0), rows = n - j0;
    // Images j0 .. j0 + nj - 1 as a basis (int16 weights 0..255; the
    // padding lanes past the pixels, never written, and the components past
    // nj stay 0).
    const size_t packed_size = size_t(kGroups) * chunks * kProjectionGroup * kProjectionChunk;
    if (own.packed.size() != packed_size || nj < kBlock) own.packed.assign(packed_size, 0);
    for (int c = 0; c < nj; ++c) {
      const uint8_t* x = images + size_t(j0 + c) * pixels;
      int16_t* to = own.packed.data() + (size_t(c / kProjectionGroup) * chunks * kProjectionGroup + c % kProjectionGroup) *
                                            kProjectionChunk;
      for (int k = 0; k < chunks; ++k, to += kProjectionGroup * kProjectionChunk) {
        const int lanes = std::min(kProjectionChunk, pixels - k * kProjectionChunk);
        for (int l = 0; l < lanes; ++l) to[l] = x[k * kProjectionChunk + l];
      }
    }
    own.sums.resize(size_t(rows) * kBlock);
    const int16::PackedBasis view{own.packed.data(), pixels, chunks, kGroups};
    Int16Sums(view, images + size_t(j0) * pixels, rows, own.sums.data(), kernel);
    // The lower triangle's entries (i, j), i >= j, down each column.
    for (int c = 0; c < nj; ++c) {
      const int j = j0 + c;
      for (int i = j; i < n; ++i) {
        const double sij = double(own.sums[size_t(i - j0) * kBlock + c]);  // < 2^31: no wrap
        g(i, j) = (sij - (r[i] + r[j]) + s) / 65025.0;
      }
    }
  });
  // The upper triangle from the lower, in tiles (both stay in cache).
  constexpr int kTile = 64;
  const long tiles = (n + kTile - 1) / kTile;
  ParallelFor(tiles, threads, [&](long tj) {
    const int j0 = int(tj) * kTile, j1 = std::min(n, j0 + kTile);
    for (int i0 = j0; i0 < n; i0 += kTile) {
      const int i1 = std::min(n, i0 + kTile);
      for (int i = i0; i < i1; ++i)
        for (int j = j0; j < std::min(j1, i); ++j) g(j, i) = g(i, j);
    }
  });
  return g;
}

}  // namespace grasptune
