// Image normalisation: a frame shifted, scaled, or with another gain, gamma or
// background level normalises to nearly the frame it came from; no hand, or
// two, is an error; the bytes do not depend on the thread count; the record
// round-trips through an archive.
#include "features/frame_normalization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "util/error.h"

namespace grasptune {
namespace {

constexpr int kW = 98, kH = 135;

// A hand-like shape, shaded: a palm (ellipse) with three fingers (capsules)
// and a thumb, brightness falling from 230 to 90 across it, on black; drawn
// centred at (cx, cy) in pixels, magnified `zoom`, with 4 x 4 samples per
// pixel (as an anti-aliased render).
double Shape(double u, double v) {  // u, v in "hand units" about the palm centre
  auto capsule = [](double u, double v, double ax, double ay, double bx, double by, double r) {
    const double dx = bx - ax, dy = by - ay;
    const double t = std::clamp(((u - ax) * dx + (v - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    const double ex = u - ax - t * dx, ey = v - ay - t * dy;
    return ex * ex + ey * ey <= r * r;
  };
  const bool palm = (u * u) / (14.0 * 14.0) + (v * v) / (18.0 * 18.0) <= 1;
  const bool fingers = capsule(u, v, -9, -12, -12, -40, 3.5) || capsule(u, v, 0, -14, 0, -44, 3.5) ||
                       capsule(u, v, 9, -12, 12, -38, 3.5) || capsule(u, v, 12, 4, 28, -8, 4);
  if (!palm && !fingers) return 0;
  return 230 - 140 * std::clamp((u + v + 40) / 90.0, 0.0, 1.0);
}

std::vector<uint8_t> Render(int w, int h, double cx, double cy, double zoom,
                            const std::function<double(double)>& intensity = nullptr, double background = 0) {
  std::vector<uint8_t> img(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      int hits = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const double u = (x + (i + 0.5) / 4 - cx) / zoom, v = (y + (j + 0.5) / 4 - cy) / zoom;
          const double s = Shape(u, v);
          if (s > 0) ++hits;
          acc += s > 0 ? (intensity ? intensity(s) : s) : 0;
        }
      const double value = acc / 16 + background * (16 - hits) / 16.0;
      img[size_t(y) * w + x] = uint8_t(std::clamp(std::lround(value), 0L, 255L));
    }
  return img;
}

FrameNormalizationOptions On() {
  FrameNormalizationOptions o;
  o.enabled = true;
  return o;
}

// The canonical framing of a few renders near the centre, as a training set's.
FrameNormalizer Fitted() {
  std::vector<uint8_t> train;
  for (double d : {-1.0, 0.0, 1.0}) {
    const auto f = Render(kW, kH, 45 + d, 80 - d, 1.3);
    train.insert(train.end(), f.begin(), f.end());
  }
  return FrameNormalizer::Fit(On(), train.data(), 3, kW, kH, 2);
}

std::vector<uint8_t> Normalized(const FrameNormalizer& fn, const std::vector<uint8_t>& img, int w = kW, int h = kH) {
  std::vector<uint8_t> out(size_t(kW) * kH);
  fn.Normalize(img.data(), w, h, out.data(), "test frame");
  return out;
}

double MeanAbsDiff(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += std::abs(int(a[i]) - int(b[i]));
  return s / double(a.size());
}

TEST(FrameNormalization, MeasuresCentreScaleAndBox) {
  const auto img = Render(kW, kH, 40, 90, 1.5);
  const Framing f = MeasureFraming(img.data(), kW, kH, On(), "f");
  EXPECT_EQ(f.background, 0);
  EXPECT_EQ(f.regions, 1);
  // The palm centre is at (40, 90); the fingers pull the centroid up.
  EXPECT_NEAR(f.centre_x, 40, 4);
  EXPECT_LT(f.centre_y, 90);
  EXPECT_GT(f.centre_y, 70);
  EXPECT_NEAR(f.box_y, 90 - 44 * 1.5 - 3.5 * 1.5, 2);
  EXPECT_NEAR(f.box_y + f.box_h, 90 + 18 * 1.5, 2);
  // Radius of gyration scales with the hand.
  const auto big = Render(kW, kH, 40, 90, 1.65);
  EXPECT_NEAR(MeasureFraming(big.data(), kW, kH, On(), "f").scale / f.scale, 1.1, 0.02);
}

TEST(FrameNormalization, ShiftedAndScaledFramesNormaliseToTheOriginal) {
  const FrameNormalizer fn = Fitted();
  const auto reference = Normalized(fn, Render(kW, kH, 45, 80, 1.3));
  // Raw, a 6-pixel shift moves far more than normalisation leaves.
  const double raw_shift = MeanAbsDiff(Render(kW, kH, 45, 80, 1.3), Render(kW, kH, 51, 80, 1.3));
  for (auto [dx, dy, zoom] : std::vector<std::tuple<double, double, double>>{
           {6, 0, 1.0}, {-3, 0, 1.0}, {0, 6, 1.0}, {3, -3, 1.0}, {0, 0, 0.9}, {0, 0, 1.1}, {4, 2, 0.95}}) {
    const auto moved = Normalized(fn, Render(kW, kH, 45 + dx, 80 + dy, 1.3 * zoom));
    const double d = MeanAbsDiff(reference, moved);
    EXPECT_LT(d, 2.5) << "shift " << dx << "," << dy << " zoom " << zoom;
    EXPECT_LT(d, raw_shift / 4) << "shift " << dx << "," << dy << " zoom " << zoom;
  }
}

TEST(FrameNormalization, GainGammaAndBackgroundAreTakenOut) {
  const FrameNormalizer fn = Fitted();
  const auto reference = Normalized(fn, Render(kW, kH, 45, 80, 1.3));
  const double raw_gain =
      MeanAbsDiff(Render(kW, kH, 45, 80, 1.3), Render(kW, kH, 45, 80, 1.3, [](double s) { return 0.8 * s; }));
  const std::vector<std::pair<const char*, std::function<double(double)>>> changes = {
      {"gain 0.8", [](double s) { return 0.8 * s; }},
      {"gain 1.1", [](double s) { return std::min(255.0, 1.1 * s); }},
      {"gamma 0.7", [](double s) { return 255 * std::pow(s / 255, 0.7); }},
      {"gamma 1.5", [](double s) { return 255 * std::pow(s / 255, 1.5); }},
  };
  for (const auto& [what, f] : changes) {
    const double d = MeanAbsDiff(reference, Normalized(fn, Render(kW, kH, 45, 80, 1.3, f)));
    EXPECT_LT(d, 1.5) << what;
    EXPECT_LT(d, raw_gain / 3) << what;
  }
  // A gray background (the hand unchanged over it).
  const double d = MeanAbsDiff(reference, Normalized(fn, Render(kW, kH, 45, 80, 1.3, nullptr, 30)));
  EXPECT_LT(d, 1.5) << "background 30";
}

TEST(FrameNormalization, FindsTheHandInALargerFrame) {
  const FrameNormalizer fn = Fitted();
  const auto reference = Normalized(fn, Render(kW, kH, 45, 80, 1.3));
  const auto large = Render(640, 480, 420, 150, 1.3 * 1.4);
  std::vector<uint8_t> out(size_t(kW) * kH);
  const Framing f = fn.Normalize(large.data(), 640, 480, out.data(), "large");
  EXPECT_GT(f.box_x, 380);
  EXPECT_LT(f.box_x + f.box_w, 490);
  EXPECT_LT(MeanAbsDiff(reference, out), 2.5);
}

TEST(FrameNormalization, NoHandOrTwoHandsAreErrors) {
  const FrameNormalizer fn = Fitted();
  std::vector<uint8_t> out(size_t(kW) * kH);
  auto message = [&](const std::vector<uint8_t>& img, int w, int h) -> std::string {
    try {
      fn.Normalize(img.data(), w, h, out.data(), "frame.png");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  const std::string empty = message(std::vector<uint8_t>(size_t(kW) * kH, 0), kW, kH);
  EXPECT_NE(empty.find("frame.png"), std::string::npos) << empty;
  EXPECT_NE(empty.find("no hand"), std::string::npos) << empty;
  // A uniform gray frame has nothing brighter than its background either.
  EXPECT_NE(message(std::vector<uint8_t>(size_t(kW) * kH, 128), kW, kH).find("no hand"), std::string::npos);
  // Two hands side by side in a wide frame.
  std::vector<uint8_t> two = Render(240, 135, 60, 80, 1.5);
  const auto right = Render(240, 135, 180, 80, 1.4);
  for (size_t i = 0; i < two.size(); ++i) two[i] = std::max(two[i], right[i]);
  const std::string several = message(two, 240, 135);
  EXPECT_NE(several.find("several"), std::string::npos) << several;
  // A few bright specks beside one hand are not a second hand.
  std::vector<uint8_t> specks = Render(kW, kH, 45, 80, 1.3);
  for (int k = 0; k < 10; ++k) specks[size_t(5 + k) * kW + 90] = 200;
  EXPECT_EQ(message(specks, kW, kH), "");
}

TEST(FrameNormalization, SameBytesWhateverTheThreadCount) {
  const FrameNormalizer fn = Fitted();
  std::vector<uint8_t> batch;
  for (int i = 0; i < 12; ++i) {
    const auto f = Render(kW, kH, 40 + i, 70 + i / 2.0, 1.3 + 0.03 * i);
    batch.insert(batch.end(), f.begin(), f.end());
  }
  std::vector<uint8_t> one(batch.size()), four(batch.size());
  fn.NormalizeBatch(batch.data(), 12, one.data(), 0, 1);
  fn.NormalizeBatch(batch.data(), 12, four.data(), 0, 4);
  EXPECT_EQ(one, four);
  EXPECT_NE(one, batch);
}

TEST(FrameNormalization, RoundTripsThroughAnArchive) {
  const FrameNormalizer fn = Fitted();
  ArchiveWriter w("system");
  fn.Save(w);
  FrameNormalizer().Save(w);
  ArchiveReader r(w.Bytes(), "system", "mem");
  const FrameNormalizer back = FrameNormalizer::Load(r);
  EXPECT_TRUE(back.enabled());
  EXPECT_EQ(back.ToJson(), fn.ToJson());
  const auto img = Render(kW, kH, 44, 83, 1.6);
  EXPECT_EQ(Normalized(back, img), Normalized(fn, img));
  EXPECT_FALSE(FrameNormalizer::Load(r).enabled());
}

TEST(FrameNormalization, InvalidOptionsAreRefused) {
  FrameNormalizationOptions o = On();
  o.min_area = 0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("min_area"), std::string::npos);
  const std::vector<uint8_t> img = Render(kW, kH, 45, 80, 1.3);
  EXPECT_THROW(FrameNormalizer::Fit(o, img.data(), 1, kW, kH), Error);
  EXPECT_THROW(FrameNormalizer::Fit(On(), img.data(), 0, kW, kH), Error);
}

}  // namespace
}  // namespace grasptune
