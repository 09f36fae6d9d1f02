#pragma once
// A small problem with a known answer for bank tests, no renderer needed:
// two "classes" whose 8-bit "images" are different random linear functions of
// a 16-angle pose that moves along a one-parameter path (like a grasp closing).
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "bank/bank_training.h"
#include "features/feature_extractor.h"
#include "pose/angles.h"

namespace grasptune::testing {

inline constexpr int kW = 16, kH = 12, kPixels = kW * kH;

struct SyntheticClass {
  Eigen::MatrixXd pixel_map;  // kPixels x 16
  JointAngles start, span;
};

struct SyntheticFrames {
  std::vector<uint8_t> images;  // n * kPixels
  Eigen::MatrixXd angles;       // n x 16
  std::vector<int> cls;
};

inline SyntheticClass MakeClass(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  SyntheticClass c;
  c.pixel_map = Eigen::MatrixXd::NullaryExpr(kPixels, kNumAngles, [&] { return 1.5 * g(rng); });
  for (int j = 0; j < kNumAngles; ++j) {
    c.start[j] = 10 * g(rng);
    c.span[j] = 20 + 10 * g(rng);
  }
  return c;
}

// n frames of class `index`: s in [0, 1] along the path plus ~1 degree noise.
inline void AddFrames(const SyntheticClass& c, int index, int n, std::mt19937_64& rng, SyntheticFrames* out) {
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < n; ++i) {
    const double s = u(rng);
    JointAngles t = c.start + s * c.span;
    // A second, smaller degree of freedom so the pose is not one-dimensional.
    const double r = u(rng) - 0.5;
    for (int j = 0; j < kNumAngles; j += 3) t[j] += 8 * r;
    for (int j = 0; j < kNumAngles; ++j) t[j] += g(rng);
    Eigen::VectorXd img = (c.pixel_map * (t - c.start - 0.5 * c.span)).array() / 3.0 + 128.0;
    for (int p = 0; p < kPixels; ++p) out->images.push_back(uint8_t(std::clamp(std::lround(img[p]), 0L, 255L)));
    out->angles.conservativeResize(out->angles.rows() + 1, kNumAngles);
    out->angles.row(out->angles.rows() - 1) = t.transpose();
    out->cls.push_back(index);
  }
}

inline RowMatrixXf ToFloatImages(const std::vector<uint8_t>& images) {
  RowMatrixXf m(images.size() / kPixels, kPixels);
  for (size_t i = 0; i < images.size(); ++i) m.data()[i] = images[i] / 255.0f;
  return m;
}

inline BankTrainOptions SmallGrid() {
  BankTrainOptions o;
  o.mdn_hidden = {5, 7};
  o.mdn_kernels = {2, 3};
  o.mlp_hidden = {5};
  o.mdn.optimizer_options.max_iterations = 150;
  o.mlp.optimizer_options.max_iterations = 200;
  return o;
}

}  // namespace grasptune::testing
