#include "features/frame_normalization.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

// The measure plus the gray-level histogram of the hand region's pixels.
struct Measured {
  Framing framing;
  std::array<int, 256> hist{};
};

int Median(std::vector<int>& v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  return v[mid];
}

Measured Measure(const uint8_t* image, int width, int height, const FrameNormalizationOptions& o,
                 const std::string& name) {
  if (width < 2 || height < 2) Fail("{}: a {}x{} frame is too small to find a hand in", name, width, height);
  Measured m;
  Framing& f = m.framing;
  std::vector<int> border;
  border.reserve(size_t(2 * (width + height)));
  for (int x = 0; x < width; ++x) {
    border.push_back(image[x]);
    border.push_back(image[size_t(height - 1) * width + x]);
  }
  for (int y = 1; y + 1 < height; ++y) {
    border.push_back(image[size_t(y) * width]);
    border.push_back(image[size_t(y) * width + width - 1]);
  }
  f.background = Median(border);
  for (int& v : border) v = std::abs(v - f.background);
  const int mad = Median(border);
  const int noise = int(std::ceil(o.noise_factor * 1.4826 * mad));
  f.threshold = std::min(255, f.background + std::max(o.min_contrast, noise));

  // 8-connected regions of foreground pixels, labelled in raster order.
  const size_t pixels = size_t(width) * height;
  std::vector<int> label(pixels, -1), stack;
  struct Region {
    long area = 0;
    size_t seed = 0;
  };
  std::vector<Region> regions;
  for (size_t start = 0; start < pixels; ++start) {
    if (image[start] <= f.threshold || label[start] >= 0) continue;
    const int id = int(regions.size());
    Region r;
    r.seed = start;
    label[start] = id;
    stack.assign(1, int(start));
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      ++r.area;
      const int px = p % width, py = p / width;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = px + dx, qy = py + dy;
          if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
          const size_t q = size_t(qy) * width + qx;
          if (label[q] >= 0 || image[q] <= f.threshold) continue;
          label[q] = id;
          stack.push_back(int(q));
        }
    }
    regions.push_back(r);
  }
  int best = -1;
  long second = 0;
  for (int i = 0; i < int(regions.size()); ++i) {
    if (regions[size_t(i)].area >= o.min_area) ++f.regions;
    if (best < 0 || regions[size_t(i)].area > regions[size_t(best)].area) {
      if (best >= 0) second = std::max(second, regions[size_t(best)].area);
      best = i;
    } else {
      second = std::max(second, regions[size_t(i)].area);
    }
  }
  if (best < 0 || regions[size_t(best)].area < o.min_area)
    Fail("{}: no hand found: no region of at least {} pixels brighter than gray level {} (background {}; largest "
         "region {} pixels)",
         name, o.min_area, f.threshold, f.background, best < 0 ? 0L : regions[size_t(best)].area);
  const long area = regions[size_t(best)].area;
  if (double(second) >= o.ambiguity_ratio * double(area))
    Fail("{}: several hands: a second bright region of {} pixels beside the largest of {} (threshold {}); crop "
         "the frame to one hand",
         name, second, area, f.threshold);

  // Moments and box of the hand region, and its histogram.
  double sx = 0, sy = 0;
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (size_t p = regions[size_t(best)].seed; p < pixels; ++p) {
    if (label[p] != best) continue;
    const int x = int(p % size_t(width)), y = int(p / size_t(width));
    sx += x + 0.5;
    sy += y + 0.5;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    ++m.hist[image[p]];
  }
  f.area = int(area);
  f.centre_x = sx / double(area);
  f.centre_y = sy / double(area);
  double q = 0;
  for (size_t p = regions[size_t(best)].seed; p < pixels; ++p) {
    if (label[p] != best) continue;
    const double dx = double(p % size_t(width)) + 0.5 - f.centre_x, dy = double(p / size_t(width)) + 0.5 - f.centre_y;
    q += dx * dx + dy * dy;
  }
  f.scale = std::sqrt(q / double(area));
  if (!(f.scale > 0)) f.scale = 0.5;  // a one-pixel-wide region; min_area >= 1 keeps it defined
  f.box_x = x0, f.box_y = y0, f.box_w = x1 - x0 + 1, f.box_h = y1 - y0 + 1;
  return m;
}

// The gray level of the hand at rank (k + 0.5) / K: the smallest level whose
// cumulative count reaches that rank.
std::array<double, FrameNormalizer::kQuantiles> Quantiles(const std::array<int, 256>& hist, long total) {
  std::array<double, FrameNormalizer::kQuantiles> q{};
  long cum = 0;
  int level = 0;
  for (int k = 0; k < FrameNormalizer::kQuantiles; ++k) {
    const double want = (k + 0.5) / FrameNormalizer::kQuantiles * double(total);
    while (level < 255 && double(cum + hist[size_t(level)]) < want) cum += hist[size_t(level++)];
    q[size_t(k)] = level;
  }
  return q;
}

}  // namespace

bool FrameNormalizationOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (min_contrast < 1 || min_contrast > 254) return fail("normalisation: min_contrast must be in 1..254");
  if (!(noise_factor >= 0 && noise_factor <= 100)) return fail("normalisation: noise_factor must be in 0..100");
  if (min_area < 1) return fail("normalisation: min_area must be at least 1");
  if (!(ambiguity_ratio > 0 && ambiguity_ratio <= 1)) return fail("normalisation: ambiguity_ratio must be in (0, 1]");
  return true;
}

nlohmann::json FrameNormalizationOptions::ToJson() const {
  if (!enabled) return {{"enabled", false}};
  return {{"enabled", true},
          {"min_contrast", min_contrast},
          {"noise_factor", noise_factor},
          {"min_area", min_area},
          {"ambiguity_ratio", ambiguity_ratio}};
}

nlohmann::json Framing::ToJson() const {
  return {{"x", box_x},           {"y", box_y},           {"width", box_w},     {"height", box_h},
          {"centre_x", centre_x}, {"centre_y", centre_y}, {"scale", scale},     {"area", area},
          {"background", background}, {"threshold", threshold}, {"regions", regions}};
}

Framing MeasureFraming(const uint8_t* image, int width, int height, const FrameNormalizationOptions& options,
                       const std::string& name) {
  return Measure(image, width, height, options, name).framing;
}

FrameNormalizer FrameNormalizer::Fit(const FrameNormalizationOptions& options, const uint8_t* images, size_t n,
                                     int width, int height, int threads) {
  std::string why;
  if (!options.IsValid(&why)) Fail("{}", why);
  FrameNormalizer fn;
  fn.options_ = options;
  fn.width_ = width;
  fn.height_ = height;
  if (!options.enabled) return fn;
  if (n == 0) Fail("normalisation: no training frames to fit on");
  const size_t pixels = size_t(width) * height;
  std::vector<Framing> framing(n);
  std::vector<std::array<double, kQuantiles>> quantiles(n);
  ParallelFor(long(n), threads, [&](long i) {
    const Measured m = Measure(images + size_t(i) * pixels, width, height, options, fmt::format("training frame {}", i));
    framing[size_t(i)] = m.framing;
    quantiles[size_t(i)] = Quantiles(m.hist, m.framing.area);
  });
  for (size_t i = 0; i < n; ++i) {  // in frame order: the same sums on any thread count
    fn.centre_x_ += framing[i].centre_x;
    fn.centre_y_ += framing[i].centre_y;
    fn.scale_ += framing[i].scale;
    for (int k = 0; k < kQuantiles; ++k) fn.quantiles_[size_t(k)] += quantiles[i][size_t(k)];
  }
  fn.centre_x_ /= double(n);
  fn.centre_y_ /= double(n);
  fn.scale_ /= double(n);
  for (double& q : fn.quantiles_) q /= double(n);
  return fn;
}

Framing FrameNormalizer::Normalize(const uint8_t* image, int width, int height, uint8_t* out,
                                   const std::string& name) const {
  GT_CHECK(options_.enabled);
  const Measured m = Measure(image, width, height, options_, name);
  const Framing& f = m.framing;

  // Gray level -> canonical level: the hand's rank onto the canonical quantiles.
  std::array<float, 256> lut{};
  const double total = f.area;
  long below = 0;
  auto canonical = [&](double rank) {
    const double pos = std::clamp(rank * kQuantiles - 0.5, 0.0, double(kQuantiles - 1));
    const int k = std::min(int(pos), kQuantiles - 2);
    const double t = pos - k;
    return quantiles_[size_t(k)] * (1 - t) + quantiles_[size_t(k + 1)] * t;
  };
  for (int v = 0; v < 256; ++v) {
    if (v > f.threshold) lut[size_t(v)] = float(canonical((double(below) + 0.5 * m.hist[size_t(v)]) / total));
    below += m.hist[size_t(v)];
  }
  const double floor_level = canonical(0);
  for (int v = f.background + 1; v <= f.threshold && v < 256; ++v)
    lut[size_t(v)] = float(floor_level * (v - f.background) / double(f.threshold + 1 - f.background));

  // Source pixels per output pixel, and the samples per output pixel when shrinking.
  const double zoom = f.scale / scale_;
  const int k = std::clamp(int(std::ceil(zoom - 1e-9)), 1, 8);
  auto value = [&](int x, int y) -> float {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0.0f;
    return lut[image[size_t(y) * width + x]];
  };
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      double acc = 0;
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
          const double sx = f.centre_x + (x + (i + 0.5) / k - centre_x_) * zoom - 0.5;
          const double sy = f.centre_y + (y + (j + 0.5) / k - centre_y_) * zoom - 0.5;
          const double fx = std::floor(sx), fy = std::floor(sy);
          const int ix = int(fx), iy = int(fy);
          const double tx = sx - fx, ty = sy - fy;
          acc += (1 - ty) * ((1 - tx) * value(ix, iy) + tx * value(ix + 1, iy)) +
                 ty * ((1 - tx) * value(ix, iy + 1) + tx * value(ix + 1, iy + 1));
        }
      out[size_t(y) * width_ + x] = uint8_t(std::clamp(std::lround(acc / (k * k)), 0L, 255L));
    }
  return f;
}

void FrameNormalizer::NormalizeBatch(const uint8_t* images, size_t n, uint8_t* out, size_t first_index,
                                     int threads) const {
  const size_t pixels = size_t(width_) * height_;
  ParallelFor(long(n), threads, [&](long i) {
    Normalize(images + size_t(i) * pixels, width_, height_, out + size_t(i) * pixels,
              fmt::format("image {}", first_index + size_t(i)));
  });
}

nlohmann::json FrameNormalizer::ToJson() const {
  nlohmann::json j = options_.ToJson();
  if (!options_.enabled) return j;
  j["centre_x"] = centre_x_;
  j["centre_y"] = centre_y_;
  j["scale"] = scale_;
  j["quantiles"] = std::vector<double>(quantiles_.begin(), quantiles_.end());
  return j;
}

void FrameNormalizer::Save(ArchiveWriter& out) const {
  ArchiveWriter w("normalization");
  w.I64("enabled", options_.enabled ? 1 : 0);
  if (options_.enabled) {
    w.I64("min_contrast", options_.min_contrast);
    w.F64("noise_factor", options_.noise_factor);
    w.I64("min_area", options_.min_area);
    w.F64("ambiguity_ratio", options_.ambiguity_ratio);
    w.I64("width", width_);
    w.I64("height", height_);
    w.F64("centre_x", centre_x_);
    w.F64("centre_y", centre_y_);
    w.F64("scale", scale_);
    Eigen::VectorXd q(kQuantiles);
    for (int k = 0; k < kQuantiles; ++k) q(k) = quantiles_[size_t(k)];
    w.VectorD("quantiles", q);
  }
  out.Child("normalization", w);
}

FrameNormalizer FrameNormalizer::Load(ArchiveReader& in) {
  ArchiveReader r = in.Child("normalization", "normalization");
  FrameNormalizer fn;
  fn.options_.enabled = r.I64("enabled") != 0;
  if (!fn.options_.enabled) return fn;
  fn.options_.min_contrast = int(r.I64("min_contrast"));
  fn.options_.noise_factor = r.F64("noise_factor");
  fn.options_.min_area = int(r.I64("min_area"));
  fn.options_.ambiguity_ratio = r.F64("ambiguity_ratio");
  const int64_t w = r.I64("width"), h = r.I64("height");
  fn.centre_x_ = r.F64("centre_x");
  fn.centre_y_ = r.F64("centre_y");
  fn.scale_ = r.F64("scale");
  const Eigen::VectorXd q = r.VectorD("quantiles");
  std::string why;
  if (!fn.options_.IsValid(&why) || w < 2 || h < 2 || w > 16384 || h > 16384 || q.size() != kQuantiles ||
      !q.allFinite() || !std::isfinite(fn.centre_x_) || !std::isfinite(fn.centre_y_) || !(fn.scale_ > 0) ||
      !std::isfinite(fn.scale_))
    Fail("model file '{}': its image normalisation record is corrupt{}", in.source(), why.empty() ? "" : " (" + why + ")");
  fn.width_ = int(w);
  fn.height_ = int(h);
  for (int k = 0; k < kQuantiles; ++k) fn.quantiles_[size_t(k)] = q(k);
  return fn;
}

}  // namespace grasptune
