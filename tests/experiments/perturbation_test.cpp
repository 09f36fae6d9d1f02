// ROBUST's perturbations do what their names say, on a small synthetic frame.
#include "experiments/perturbation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace grasptune {
namespace {

constexpr int kW = 20, kH = 24;

// A bright 6x8 block (levels 100..170 by column) at (7, 8) on black.
std::vector<uint8_t> Frame() {
  std::vector<uint8_t> f(size_t(kW) * kH, 0);
  for (int y = 8; y < 16; ++y)
    for (int x = 7; x < 13; ++x) f[size_t(y) * kW + x] = uint8_t(100 + 14 * (x - 7));
  return f;
}

const Perturbation& Named(const std::string& name) {
  for (const auto& p : RobustPerturbations())
    if (p.name == name) return p;
  ADD_FAILURE() << "no perturbation " << name;
  return RobustPerturbations().front();
}

std::vector<uint8_t> Apply(const std::string& name, uint64_t seed = 1) {
  std::vector<uint8_t> f = Frame();
  ApplyPerturbation(Named(name), f.data(), 1, kW, kH, seed, 1);
  return f;
}

uint8_t At(const std::vector<uint8_t>& f, int x, int y) { return f[size_t(y) * kW + x]; }

TEST(Perturbation, TheIssuesTable) {
  std::vector<std::string> names;
  for (const auto& p : RobustPerturbations()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"shift-x-3", "shift-x-6", "shift-y-3", "shift-y-6", "scale-0.9",
                                             "scale-0.95", "scale-1.1", "gain-0.8", "gain-1.2", "gamma-0.7",
                                             "gamma-1.5", "background-30", "noise-8", "blur-3x3"}));
}

TEST(Perturbation, ShiftsMoveByWholePixelsAndBringInBlack) {
  const auto f = Frame(), x3 = Apply("shift-x-3"), y6 = Apply("shift-y-6");
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      EXPECT_EQ(At(x3, x, y), x >= 3 ? At(f, x - 3, y) : 0) << x << "," << y;
      EXPECT_EQ(At(y6, x, y), y >= 6 ? At(f, x, y - 6) : 0) << x << "," << y;
    }
}

TEST(Perturbation, ScaleIsAboutTheCentre) {
  const auto big = Apply("scale-1.1"), small = Apply("scale-0.9");
  auto area = [](const std::vector<uint8_t>& f) {
    int n = 0;
    for (uint8_t v : f) n += v > 50;
    return n;
  };
  EXPECT_GT(area(big), area(Frame()));
  EXPECT_LT(area(small), area(Frame()));
  // The frame centre (10, 12) is a fixed point: a pixel there keeps its level.
  EXPECT_NEAR(At(big, 10, 12), At(Frame(), 10, 12), 8);
}

TEST(Perturbation, GrayLevelChanges) {
  const auto f = Frame(), gain = Apply("gain-1.2"), gamma = Apply("gamma-1.5"), bg = Apply("background-30");
  for (size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(gain[i], std::min(255L, std::lround(f[i] * 1.2)));
    EXPECT_EQ(gamma[i], std::lround(255 * std::pow(f[i] / 255.0, 1.5)));
    EXPECT_EQ(bg[i], f[i] == 0 ? 30 : f[i]);
  }
}

TEST(Perturbation, NoiseIsSeededAndBlurAverages) {
  EXPECT_EQ(Apply("noise-8", 5), Apply("noise-8", 5));
  EXPECT_NE(Apply("noise-8", 5), Apply("noise-8", 6));
  const auto f = Frame(), noisy = Apply("noise-8");
  double sq = 0;
  int n = 0;
  for (size_t i = 0; i < f.size(); ++i)
    if (f[i] > 20) sq += (noisy[i] - f[i]) * (noisy[i] - f[i]), ++n;  // unclipped pixels
  EXPECT_NEAR(std::sqrt(sq / n), 8, 3);
  const auto blur = Apply("blur-3x3");
  EXPECT_EQ(At(blur, 10, 12), At(f, 10, 12));  // inside a linear ramp the mean is the centre
  EXPECT_EQ(At(blur, 6, 12), std::lround((100 + 100 + 100) / 9.0));  // left of the block
}

TEST(Perturbation, SameBytesWhateverTheThreadCount) {
  std::vector<uint8_t> batch;
  for (int i = 0; i < 9; ++i) {
    const auto f = Frame();
    batch.insert(batch.end(), f.begin(), f.end());
  }
  for (const auto& p : RobustPerturbations()) {
    std::vector<uint8_t> one = batch, four = batch;
    ApplyPerturbation(p, one.data(), 9, kW, kH, 3, 1);
    ApplyPerturbation(p, four.data(), 9, kW, kH, 3, 4);
    EXPECT_EQ(one, four) << p.name;
    EXPECT_NE(one, batch) << p.name;
  }
}

}  // namespace
}  // namespace grasptune
