#pragma once
// Modules with random weights and non-trivial standardisations, for the
// evaluator tests (compiled_module_test, module_group_test).
#include <random>

#include "bank/module.h"

namespace grasptune::testing {

// A module with random weights and non-trivial standardisations: the float
// evaluator must agree with the reference double Mdn/Mlp predictions.
inline Module RandomModule(int d, int h, int k, int l, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  Module m;
  m.key = {"PG", 20, 0};
  m.inverse = Mdn(d, h, k, kNumAngles);
  m.inverse.parameters() = Eigen::VectorXd::NullaryExpr(m.inverse.num_parameters(), [&] { return g(rng); });
  m.inverse.input_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(50, d, [&] { return 3 + 2 * g(rng); }));
  m.inverse.target_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(50, kNumAngles, [&] { return 40 + 20 * g(rng); }));
  m.forward = Mlp({kNumAngles, l, d});
  m.forward.InitRandom(rng);
  m.forward.input_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(50, kNumAngles, [&] { return 40 + 20 * g(rng); }));
  m.forward.target_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(50, d, [&] { return -1 + 5 * g(rng); }));
  return m;
}

}  // namespace grasptune::testing
