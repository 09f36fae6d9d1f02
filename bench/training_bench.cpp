// The training stages of `grasptune reproduce`, each on a small real split:
// precision grips from three views (-20, 0, 20), 11 actions of 60 frames, 5
// actions for training and 5 for validation per module (300 + 300 frames per
// module, as in the `paper` data set). The data set and its features are
// made once per process and not timed.
#include <benchmark/benchmark.h>

#include "bank/bank_training.h"
#include "dataset/generator.h"
#include "experiments/bank_builder.h"
#include "nn/mdn.h"

namespace grasptune {
namespace {

BankSpec SmallSpec() {
  BankSpec spec;
  spec.classes = {"PG"};
  spec.views = {-20, 0, 20};
  spec.split = {5, 5, 1};
  spec.seed = 1;
  return spec;
}

const Dataset& SmallDataset() {
  static const Dataset data = [] {
    GenerateOptions o;
    o.classes = {"PG"};
    o.azimuths_deg = {-20, 0, 20};
    o.actions = 11;
    o.action.frames = 60;
    return GenerateDataset(o);
  }();
  return data;
}

const PreparedFeatures& SmallFeatures() {
  static const PreparedFeatures prep = PrepareFeatures(SmallDataset(), "bench", SmallSpec());
  return prep;
}

// Split, frame normalisation and 30 PCA features of the 900 training frames,
// features of every training and validation frame (2 threads): what
// `reproduce` does once per (experiment, repeat) and normalisation setting.
void BM_PrepareFeatures(benchmark::State& state) {
  const Dataset& data = SmallDataset();
  for (auto _ : state) {
    PreparedFeatures p = PrepareFeatures(data, "bench", SmallSpec());
    benchmark::DoNotOptimize(p.modules.data());
  }
}
BENCHMARK(BM_PrepareFeatures)->Unit(benchmark::kMillisecond)->UseRealTime();

// One loss + gradient of a module-sized MDN (H = 9, K = 10, 300 frames: one
// block of 256 and one of 44), on one thread as inside the bank's jobs.
void BM_MdnModuleEpoch(benchmark::State& state) {
  const ModuleData& d = SmallFeatures().modules.front();
  std::mt19937_64 rng(1);
  Mdn mdn(int(d.x_train.cols()), 9, 10, int(d.t_train.cols()));
  mdn.target_standardizer().Fit(d.t_train);
  const Eigen::MatrixXd ts = mdn.target_standardizer().Apply(d.t_train);
  mdn.Init(ts, rng);
  MdnLoss loss(mdn, d.x_train, ts);
  Eigen::VectorXd g;
  for (auto _ : state) benchmark::DoNotOptimize(loss.EvaluateWithGradient(mdn.parameters(), &g));
  state.SetItemsProcessed(state.iterations() * d.x_train.rows());
}
BENCHMARK(BM_MdnModuleEpoch)->Unit(benchmark::kMicrosecond);

// One module's grid search with preset `best`'s options (the skip path, 24
// MDN grid points, 3 forward grid points), on `threads` threads.
void BM_TrainModuleGrid(benchmark::State& state) {
  const std::vector<ModuleData> one{SmallFeatures().modules.front()};
  BankTrainOptions o;
  o.threads = int(state.range(0));
  for (auto _ : state) {
    std::vector<Module> m = TrainModules(one, o);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_TrainModuleGrid)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole bank of three modules (81 jobs), 2 threads.
void BM_TrainBank(benchmark::State& state) {
  const std::vector<ModuleData>& modules = SmallFeatures().modules;
  BankTrainOptions o;
  o.threads = 2;
  for (auto _ : state) {
    std::vector<Module> m = TrainModules(modules, o);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_TrainBank)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace grasptune
