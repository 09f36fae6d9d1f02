#include "features/frame_normalization.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"
#include "util/image.h"
#include "util/parallel.h"

namespace grasptune {
namespace {

int Median(std::vector<int>& v) {
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(mid), v.end());
  return v[mid];
}

FrameMeasure Measure(const uint8_t* image, int width, int height, const FrameNormalizationOptions& o,
                 const std::string& name) {
  if (width < 2 || height < 2) Fail("{}: a {}x{} frame is too small to find a hand in", name, width, height);
  FrameMeasure m;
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

  // 8-connected regions of foreground pixels, labelled in raster order, with
  // their moments and boxes gathered on the way.
  const size_t pixels = size_t(width) * height;
  std::vector<int> label(pixels, -1), stack;
  struct Region {
    long area = 0;
    double sx = 0, sy = 0, sxx = 0, syy = 0;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::vector<Region> regions;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t start = size_t(y) * width + x;
      if (image[start] <= f.threshold || label[start] >= 0) continue;
      const int id = int(regions.size());
      Region r;
      r.x0 = r.x1 = x, r.y0 = r.y1 = y;
      label[start] = id;
      stack.assign(1, int(start));
      while (!stack.empty()) {
        const int p = stack.back();
        stack.pop_back();
        const int px = p % width, py = p / width;
        ++r.area;
        r.sx += px, r.sy += py, r.sxx += double(px) * px, r.syy += double(py) * py;
        r.x0 = std::min(r.x0, px), r.x1 = std::max(r.x1, px), r.y0 = std::min(r.y0, py), r.y1 = std::max(r.y1, py);
        const int ylo = std::max(py - 1, 0), yhi = std::min(py + 1, height - 1);
        const int xlo = std::max(px - 1, 0), xhi = std::min(px + 1, width - 1);
        for (int qy = ylo; qy <= yhi; ++qy)
          for (int qx = xlo; qx <= xhi; ++qx) {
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
  const Region& h = regions[size_t(best)];
  if (double(second) >= o.ambiguity_ratio * double(h.area))
    Fail("{}: several hands: a second bright region of {} pixels beside the largest of {} (threshold {}); crop "
         "the frame to one hand",
         name, second, h.area, f.threshold);

  // Centroid (pixel centres at +0.5), radius of gyration, box, histogram.
  const double n = double(h.area);
  const double mx = h.sx / n, my = h.sy / n;
  f.area = int(h.area);
  f.centre_x = mx + 0.5;
  f.centre_y = my + 0.5;
  f.scale = std::sqrt(std::max(0.0, (h.sxx / n - mx * mx) + (h.syy / n - my * my)));
  if (!(f.scale > 0.5)) f.scale = 0.5;  // a one-pixel region; min_area >= 1 keeps it defined
  f.box_x = h.x0, f.box_y = h.y0, f.box_w = h.x1 - h.x0 + 1, f.box_h = h.y1 - h.y0 + 1;
  for (int y = h.y0; y <= h.y1; ++y)
    for (int x = h.x0; x <= h.x1; ++x) {
      const size_t p = size_t(y) * width + x;
      if (label[p] == best) ++m.hist[image[p]];
    }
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

FrameMeasure MeasureFrame(const uint8_t* image, int width, int height, const FrameNormalizationOptions& options,
                          const std::string& name) {
  return Measure(image, width, height, options, name);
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
    const FrameMeasure m = Measure(images + size_t(i) * pixels, width, height, options, fmt::format("training frame {}", i));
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
  return Normalize(image, width, height, Measure(image, width, height, options_, name), out);
}

Framing FrameNormalizer::Normalize(const uint8_t* image, int width, int height, const FrameMeasure& m,
                                   uint8_t* out) const {
  GT_CHECK(options_.enabled);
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

  // Source pixels per output pixel, and the samples per output pixel when it
  // shrinks by more than a quarter (bilinear alone would skip source pixels).
  const double zoom = f.scale / scale_;
  const int k = zoom <= 1.25 ? 1 : std::min(8, int(std::ceil(zoom)));
  // The mapped source, padded by a zero border, so that every bilinear tap
  // lands inside it: a tap outside the source reads the border (background).
  const int pw = width + 2;
  std::vector<float> padded(size_t(pw) * (height + 2), 0.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) padded[size_t(y + 1) * pw + x + 1] = lut[image[size_t(y) * width + x]];
  // The mapping is a scale and shift per axis: taps and weights per sample column and row.
  struct Tap {
    int at;      // padded index of the first tap
    float frac;  // weight of the second
  };
  auto taps = [&](int out, double centre, double canonical, int size) {
    std::vector<Tap> t(size_t(out) * k);
    for (int c = 0; c < out * k; ++c) {
      const double s = centre + ((c + 0.5) / k - canonical) * zoom - 0.5;
      const double fl = std::floor(s);
      if (fl < -1 || fl > size - 1) {
        t[size_t(c)] = {0, 0.0f};  // both taps outside: the zero border
      } else {
        t[size_t(c)] = {int(fl) + 1, float(s - fl)};
      }
    }
    return t;
  };
  const std::vector<Tap> tx = taps(width_, f.centre_x, centre_x_, width);
  const std::vector<Tap> ty = taps(height_, f.centre_y, centre_y_, height);
  const float norm = 1.0f / float(k * k);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      float acc = 0;
      for (int j = 0; j < k; ++j) {
        const Tap& r = ty[size_t(y) * k + j];
        const float* row0 = padded.data() + size_t(r.at) * pw;
        const float* row1 = r.at + 1 < height + 2 ? row0 + pw : row0;
        for (int i = 0; i < k; ++i) {
          const Tap& c = tx[size_t(x) * k + i];
          const int c1 = c.at + 1 < pw ? c.at + 1 : c.at;
          const float top = row0[c.at] + c.frac * (row0[c1] - row0[c.at]);
          const float bottom = row1[c.at] + c.frac * (row1[c1] - row1[c.at]);
          acc += top + r.frac * (bottom - top);
        }
      }
      out[size_t(y) * width_ + x] = GrayLevel(acc * norm);  // acc * norm is a float in [0, 255]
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
