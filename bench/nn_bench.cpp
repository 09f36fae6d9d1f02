// The learning core's speed figures (issue 3, section 6): one full-batch loss
// and gradient of the paper-sized MDN and MLP, and a 30-component PCA fit.
// Compare with bench/torch_nn_bench.py (same sizes, PyTorch, 2 threads).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "features/pca.h"
#include "nn/mdn.h"
#include "nn/mlp.h"
#include "nn/random.h"

namespace grasptune {
namespace {

Eigen::MatrixXd Gaussian(int rows, int cols, std::mt19937_64& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = Normal(rng);
  return m;
}

// N = 2000 samples, D = 30 features, H = 9 hidden, K = 10 kernels, 16 angles.
void BM_MdnEpoch(benchmark::State& state) {
  std::mt19937_64 rng(1);
  Mdn mdn(30, 9, 10, 16);
  Eigen::MatrixXd x = Gaussian(2000, 30, rng), t = Gaussian(2000, 16, rng);
  mdn.Init(t, rng);
  MdnLoss loss(mdn, x, t);
  Eigen::VectorXd g;
  for (auto _ : state) benchmark::DoNotOptimize(loss.EvaluateWithGradient(mdn.parameters(), &g));
  state.SetItemsProcessed(state.iterations() * 2000);
}
BENCHMARK(BM_MdnEpoch)->Unit(benchmark::kMicrosecond);

// Forward model 16 -> 9 tanh -> 30, N = 2000.
void BM_MlpEpoch(benchmark::State& state) {
  std::mt19937_64 rng(2);
  Mlp mlp({16, 9, 30});
  mlp.InitRandom(rng);
  MlpLoss loss(mlp, Gaussian(2000, 16, rng), Gaussian(2000, 30, rng));
  Eigen::VectorXd g;
  for (auto _ : state) benchmark::DoNotOptimize(loss.EvaluateWithGradient(mlp.parameters(), &g));
  state.SetItemsProcessed(state.iterations() * 2000);
}
BENCHMARK(BM_MlpEpoch)->Unit(benchmark::kMicrosecond);

// 30 components of 2,000 images of 135 x 98 pixels. The images are random
// mixtures of 60 smooth random patterns plus pixel noise, so the spectrum
// decays as for real renderings (white noise would have no principal
// subspace to find), rounded to 8-bit levels. Peer: bench/sklearn_pca_bench.py (scikit-learn's
// randomized PCA of images built the same way). Uses omp_get_max_threads();
// the fit's bytes do not depend on it. Like the peer, one fit first that is
// not timed (the process's first fit also pays for fresh memory and the
// thread pool: about 0.15 s more here), then the median of 5.
void BM_PcaFit(benchmark::State& state) {
  constexpr int kW = 135, kH = 98, kN = 2000, kPatterns = 60;
  std::mt19937_64 rng(3);
  Eigen::MatrixXf patterns(kPatterns, kW * kH);
  for (int k = 0; k < kPatterns; ++k) {
    const double fx = Uniform(rng, 0.5, 6), fy = Uniform(rng, 0.5, 6), ph = Uniform(rng, 0, 6.28);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        patterns(k, y * kW + x) = float(std::sin(fx * x / kW * 6.28 + ph) * std::cos(fy * y / kH * 6.28));
  }
  RowMatrixXf images(kN, kW * kH);
  for (int i = 0; i < kN; ++i) {
    Eigen::RowVectorXf c(kPatterns);
    for (int k = 0; k < kPatterns; ++k) c[k] = float(Normal(rng) / (1 + k));
    images.row(i) = (c * patterns).array() * 0.1f + 0.5f;
    for (int j = 0; j < kW * kH; ++j) images(i, j) += float(0.01 * Normal(rng));
  }
  // As 8-bit levels, like every image grasptune renders or reads (byte / 255):
  // the PCA then takes its Gram matrix from exact integer products.
  for (Eigen::Index e = 0; e < images.size(); ++e)
    images.data()[e] = std::nearbyint(std::clamp(images.data()[e], 0.0f, 1.0f) * 255.0f) * (1.0f / 255.0f);
  auto fit = [&] {
    Pca pca(30);
    std::mt19937_64 fit_rng(4);
    pca.Fit(images, fit_rng);
    benchmark::DoNotOptimize(pca.basis().data());
  };
  fit();
  for (auto _ : state) fit();
}
BENCHMARK(BM_PcaFit)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace grasptune
