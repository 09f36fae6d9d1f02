#include "features/projection_kernel.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "util/error.h"

namespace grasptune {

namespace {
// The projection is of centred pixels, p - 128 in [-128, 127]: half the
// range of p, so twice the scale fits under the overflow bound.
constexpr int64_t kPixelCentre = int16::kPixelCentre, kPixelMax = 128;
}  // namespace

QuantizedBasis QuantizeBasis(const Eigen::Ref<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic,
                                                                  Eigen::RowMajor>>& basis,
                             const Eigen::Ref<const Eigen::VectorXf>& mean) {
  GT_CHECK(basis.cols() == mean.size());
  QuantizedBasis q;
  q.pixels = int(basis.cols());
  q.dims = int(basis.rows());
  q.chunks = (q.pixels + kProjectionChunk - 1) / kProjectionChunk;
  q.groups = (q.dims + kProjectionGroup - 1) / kProjectionGroup;
  q.packed.assign(size_t(q.groups) * q.chunks * kProjectionGroup * kProjectionChunk, 0);
  q.dequant.assign(q.dims, 0.0);
  q.offset.assign(q.dims, 0.0);
  q.bound.assign(q.dims, 0);
  q.centring.assign(q.dims, 0);
  constexpr double kMaxSum = double(std::numeric_limits<int32_t>::max());
  for (int d = 0; d < q.dims; ++d) {
    const auto row = basis.row(d).cast<double>();
    q.offset[d] = row.dot(mean.cast<double>());
    const double abs_sum = row.cwiseAbs().sum(), abs_max = row.cwiseAbs().maxCoeff();
    if (!(abs_max > 0) || !std::isfinite(abs_sum)) continue;  // a zero component projects to 0 - offset
    // Rounding adds at most 0.5 per weight to the sum, hence the margin.
    double scale = std::min(32767.0 / abs_max, (kMaxSum / kPixelMax - 0.5 * q.pixels) / abs_sum);
    int64_t abs_q = 0, sum_q = 0;
    for (;; scale *= 0.999) {
      abs_q = sum_q = 0;
      for (int i = 0; i < q.pixels; ++i) {
        const int64_t w = std::llround(row[i] * scale);
        abs_q += std::llabs(w);
        sum_q += w;
      }
      if (kPixelMax * abs_q <= std::numeric_limits<int32_t>::max()) break;
    }
    q.bound[d] = kPixelMax * abs_q;
    q.centring[d] = int32_t(kPixelCentre * sum_q);
    q.dequant[d] = 1.0 / (255.0 * scale);
    // sum q p = sum q (p - 128) + 128 sum q: the centring goes into the offset.
    q.offset[d] -= kPixelCentre * double(sum_q) * q.dequant[d];
    const int g = d / kProjectionGroup, c = d % kProjectionGroup;
    for (int i = 0; i < q.pixels; ++i) {
      const int k = i / kProjectionChunk, lane = i % kProjectionChunk;
      q.packed[((size_t(g) * q.chunks + k) * kProjectionGroup + c) * kProjectionChunk + lane] =
          int16_t(std::llround(row[i] * scale));
    }
  }
  return q;
}

namespace {

struct KernelEntry {
  Int16Kernel id;
  int16::SumsFn fn;
};

// In the order of preference when the CPU has several. AVX512-VNNI does in
// one instruction what AVX-512BW does in two; the 256-bit kernels come after
// the 512-bit ones (measured on Zen 5: see README.md, "Speed").
constexpr KernelEntry kKernels[] = {
#if defined(__x86_64__)
    {Int16Kernel::kAvx512Vnni, &int16::SumsAvx512Vnni},
    {Int16Kernel::kAvx512Bw, &int16::SumsAvx512Bw},
    {Int16Kernel::kAvxVnni, &int16::SumsAvxVnni},
    {Int16Kernel::kAvx2, &int16::SumsAvx2},
#endif
    {Int16Kernel::kReference, &int16::SumsReference},
};

const KernelEntry* Find(Int16Kernel k) {
  for (const auto& e : kKernels)
    if (e.id == k) return &e;
  return nullptr;
}

std::string NameList(bool supported_only) {
  std::string s;
  for (Int16Kernel k : kAllInt16Kernels) {
    if (supported_only && !Int16KernelSupported(k)) continue;
    if (!s.empty()) s += ", ";
    s += Int16KernelName(k);
  }
  return s;
}

}  // namespace

const char* Int16KernelName(Int16Kernel k) {
  switch (k) {
    case Int16Kernel::kReference: return "reference";
    case Int16Kernel::kAvx2: return "avx2";
    case Int16Kernel::kAvx512Bw: return "avx512bw";
    case Int16Kernel::kAvx512Vnni: return "avx512vnni";
    case Int16Kernel::kAvxVnni: return "avxvnni";
  }
  return "unknown";
}

#if defined(__x86_64__) || defined(__i386__)
// AVX-VNNI (CPUID leaf 7, sub-leaf 1, EAX bit 4), asked of the CPU directly:
// clang 14's __builtin_cpu_supports does not know the name.
static bool HasAvxVnni() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid_count(7, 1, &a, &b, &c, &d)) return false;
  return (a >> 4) & 1u;
}
#endif

bool Int16KernelSupported(Int16Kernel k) {
  if (Find(k) == nullptr) return false;
#if defined(__x86_64__)
  // __builtin_cpu_supports also asks the OS (XGETBV) whether it saves the
  // ymm / zmm state, not only the CPU.
  switch (k) {
    case Int16Kernel::kReference: return true;
    case Int16Kernel::kAvx2: return __builtin_cpu_supports("avx2");
    case Int16Kernel::kAvx512Bw: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    case Int16Kernel::kAvx512Vnni:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512vnni");
    case Int16Kernel::kAvxVnni: return __builtin_cpu_supports("avx2") && HasAvxVnni();
  }
  return false;
#else
  return k == Int16Kernel::kReference;
#endif
}

Int16Kernel SelectInt16Kernel(const char* forced) {
  if (forced == nullptr || *forced == '\0') {
    for (const auto& e : kKernels)
      if (Int16KernelSupported(e.id)) return e.id;
    return Int16Kernel::kReference;
  }
  for (Int16Kernel k : kAllInt16Kernels) {
    if (std::strcmp(forced, Int16KernelName(k)) != 0) continue;
    if (!Int16KernelSupported(k))
      Fail("GRASPTUNE_KERNEL={}: this CPU (or build) lacks that kernel; the ones it runs: {}", forced,
           NameList(true));
    return k;
  }
  Fail("GRASPTUNE_KERNEL={}: no such kernel; the kernels are {} (this CPU runs {})", forced, NameList(false),
       NameList(true));
}

Int16Kernel ActiveInt16Kernel() {
  static const Int16Kernel k = SelectInt16Kernel(std::getenv("GRASPTUNE_KERNEL"));
  return k;
}

const char* ProjectionKernelName() { return Int16KernelName(ActiveInt16Kernel()); }

void ProjectQuantized(const QuantizedBasis& q, const uint8_t* images, int n, float* features) {
  ProjectQuantized(q, images, n, features, ActiveInt16Kernel());
}

void Int16Sums(const int16::PackedBasis& basis, const uint8_t* images, int n, int32_t* sums, Int16Kernel kernel) {
  const KernelEntry* e = Find(kernel);
  GT_CHECK(e != nullptr && Int16KernelSupported(kernel));
  if (n > 0) e->fn(basis, images, n, sums);
}

void ProjectQuantized(const QuantizedBasis& q, const uint8_t* images, int n, float* features, Int16Kernel kernel) {
  const KernelEntry* e = Find(kernel);
  GT_CHECK(e != nullptr && Int16KernelSupported(kernel));
  const int16::PackedBasis view{q.packed.data(), q.pixels, q.chunks, q.groups};
  const int padded = q.groups * kProjectionGroup;
  // Blocks of 4 images (the most any kernel takes in one pass): the sums of
  // a block fit on the stack for the usual dimensions.
  constexpr int kBlock = 4, kStackDims = 64;
  alignas(64) int32_t stack_sums[kBlock * kStackDims];
  std::vector<int32_t> heap_sums;
  int32_t* sums = stack_sums;
  if (padded > kStackDims) {
    heap_sums.resize(size_t(kBlock) * padded);
    sums = heap_sums.data();
  }
  for (int i0 = 0; i0 < n; i0 += kBlock) {
    const int m = std::min(kBlock, n - i0);
    e->fn(view, images + size_t(i0) * q.pixels, m, sums);
    // One conversion, here, for every kernel: the floats depend only on the
    // integer sums. Centring modulo 2^32 gives the exact centred sum.
    for (int i = 0; i < m; ++i)
      for (int d = 0; d < q.dims; ++d) {
        const auto centred = int32_t(uint32_t(sums[size_t(i) * padded + d]) - uint32_t(q.centring[d]));
        features[size_t(i0 + i) * q.dims + d] = float(double(centred) * q.dequant[d] - q.offset[d]);
      }
  }
}

}  // namespace grasptune
