#pragma once
// The arithmetic shared by Mlp and Mdn: a tanh MLP evaluated over a whole
// batch at once, samples as columns (features x N), so that every layer is one
// dense matrix product. Parameter layout: see Mlp in nn/mlp.h.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

namespace grasptune {

// The most parameters a network may have: every offset into the parameter
// vector then fits an int.
inline constexpr int64_t kMaxMlpParameters = 2147483647;
// Number of parameters of the layer sizes; throws Error for a size below 1 or
// a count above kMaxMlpParameters (computed in 64 bits, so it cannot wrap).
int MlpParameterCount(const std::vector<int>& sizes);

struct MlpActivations {
  std::vector<Eigen::MatrixXd> hidden;  // tanh outputs of each hidden layer, size_l x N
  Eigen::MatrixXd output;               // linear outputs, out x N
};

// tanh of every element, vectorised (through exp); within 4e-16 of std::tanh.
void TanhInPlace(Eigen::MatrixXd& a);
// x: in x N (standardised). Fills act.
void MlpForward(const std::vector<int>& sizes, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& x,
                MlpActivations* act);
// Back-propagates dE/d(output) (out x N) to the parameter gradient (resized
// and overwritten).
void MlpBackward(const std::vector<int>& sizes, const double* w, const Eigen::Ref<const Eigen::MatrixXd>& x,
                 const MlpActivations& act, const Eigen::MatrixXd& d_output, Eigen::VectorXd* grad);
// Scaled-uniform initial weights for tanh units: each unit's summed input has
// about unit variance for standardised inputs.
void MlpInitWeights(const std::vector<int>& sizes, double* w, std::mt19937_64& rng);
// 1 for every connection weight, 0 for every bias, in the parameter layout:
// the mask of the weight-decay prior (biases only shift units and stay free).
Eigen::VectorXd MlpWeightMask(const std::vector<int>& sizes);

}  // namespace grasptune
