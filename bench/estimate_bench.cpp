// BM_Estimate: estimation throughput of the paper's largest bank, 18 modules
// (2 classes x 9 views; MDN H=9, K=10; forward L=9; D=30) on 135x98 8-bit
// images. Weights are random: the cost does not depend on their values.
// The int16 projection kernel in use (GRASPTUNE_KERNEL=<name> forces one) is
// in the context ("projection_kernel") and in each line's label.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <random>

#include "bank/module_bank.h"
#include "features/projection_kernel_choice.h"
#include "features/pca.h"

namespace grasptune {
namespace {

// Before the benchmarks run: the kernel goes into the report's context, and
// a bad GRASPTUNE_KERNEL stops here with its message.
const bool kKernelInContext = [] {
  try {
    benchmark::AddCustomContext("projection_kernel", ProjectionKernelName());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grasptune_bench: %s\n", e.what());
    std::exit(1);
  }
  return true;
}();

constexpr int kWidth = 98, kHeight = 135, kPixels = kWidth * kHeight, kDims = 30;

std::vector<uint8_t> RandomImages(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<uint8_t> v(n * kPixels);
  for (auto& p : v) p = uint8_t(rng() >> 56);
  return v;
}

const ModuleBank& Bank() {
  static const ModuleBank bank = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g(0, 1);
    auto pca = std::make_unique<Pca>(kDims);
    std::vector<uint8_t> fit = RandomImages(64, 2);
    RowMatrixXf f(64, kPixels);
    for (size_t i = 0; i < fit.size(); ++i) f.data()[i] = fit[i] / 255.0f;
    pca->Fit(f, rng);
    std::vector<Module> modules;
    for (const char* cls : {"PG", "WH"})
      for (int view = -80; view <= 80; view += 20) {
        Module m;
        m.key = {cls, double(view), 0};
        m.inverse = Mdn(kDims, 9, 10, kNumAngles);
        m.inverse.parameters() = Eigen::VectorXd::NullaryExpr(m.inverse.num_parameters(), [&] { return 0.3 * g(rng); });
        m.inverse.input_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(20, kDims, [&] { return g(rng); }));
        m.inverse.target_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(20, kNumAngles, [&] { return 30 * g(rng); }));
        // The linear skip path and pose clamp that training gives every module.
        m.skip.x_mean = Eigen::RowVectorXd::Zero(kDims);
        m.skip.t_mean = Eigen::RowVectorXd::Constant(kNumAngles, 30);
        m.skip.w = Eigen::MatrixXd::NullaryExpr(kDims, kNumAngles, [&] { return g(rng); });
        m.pose_min = Eigen::RowVectorXd::Constant(kNumAngles, -10);
        m.pose_max = Eigen::RowVectorXd::Constant(kNumAngles, 90);
        m.forward = Mlp({kNumAngles, 9, kDims});
        m.forward.InitRandom(rng);
        m.forward.input_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(20, kNumAngles, [&] { return 30 * g(rng); }));
        m.forward.target_standardizer().Fit(Eigen::MatrixXd::NullaryExpr(20, kDims, [&] { return g(rng); }));
        modules.push_back(std::move(m));
      }
    return ModuleBank(std::move(pca), std::move(modules));
  }();
  return bank;
}

// CPU seconds of the whole process (all threads): on a shared machine the
// wall time depends on the neighbours, the CPU time per image much less.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void SetCpuPerImage(benchmark::State& state, double cpu_seconds, double images) {
  state.counters["cpu_us_per_image"] = benchmark::Counter(1e6 * cpu_seconds / images);
}

// A batch of images per call, parallel over image blocks (arg: batch size).
void BM_Estimate_Batched(benchmark::State& state) {
  const ModuleBank& bank = Bank();
  state.SetLabel(ProjectionKernelName());
  const size_t n = size_t(state.range(0));
  std::vector<uint8_t> images = RandomImages(n, 3);
  EstimateOptions o;
  o.threads = 2;
  Estimates out;
  bank.EstimateInto(images.data(), n, o, &out);  // warm the buffers and the thread pool
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    bank.EstimateInto(images.data(), n, o, &out);
    benchmark::DoNotOptimize(out.angles.data());
  }
  SetCpuPerImage(state, ProcessCpuSeconds() - cpu0, double(state.iterations()) * double(n));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_Estimate_Batched)->Arg(1024)->Arg(8192)->UseRealTime()->Unit(benchmark::kMillisecond);

// The FE stage alone (the PCA projection), batched, to split the cost (args:
// batch size, threads).
void BM_Estimate_ProjectOnly(benchmark::State& state) {
  const ModuleBank& bank = Bank();
  state.SetLabel(ProjectionKernelName());
  const size_t n = size_t(state.range(0));
  std::vector<uint8_t> images = RandomImages(n, 3);
  benchmark::DoNotOptimize(bank.Features(images.data(), n, int(state.range(1))).data());
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    RowMatrixF x = bank.Features(images.data(), n, int(state.range(1)));
    benchmark::DoNotOptimize(x.data());
  }
  SetCpuPerImage(state, ProcessCpuSeconds() - cpu0, double(state.iterations()) * double(n));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_Estimate_ProjectOnly)->Args({1, 1})->Args({1024, 1})->Args({1024, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

// The modules alone, one thread, on the features of random images, grouped
// as the bank groups them (ModuleGroups): the rest of BM_Estimate_Batched's
// cost after BM_Estimate_ProjectOnly's.
void BM_Estimate_ModulesOnly(benchmark::State& state) {
  const ModuleBank& bank = Bank();
  constexpr int kImages = 256;
  std::vector<uint8_t> images = RandomImages(kImages, 3);
  const RowMatrixF x = bank.Features(images.data(), kImages, 1);
  std::vector<CompiledModule> compiled;
  for (const Module& m : bank.modules()) compiled.emplace_back(m);
  const ModuleGroups groups(compiled);
  const int m = bank.num_modules();
  RowMatrixF poses(kImages, m * kNumAngles), errors(kImages, m);
  GroupScratch s;
  for (auto _ : state) {
    groups.Evaluate(x.data(), kImages, poses.data(), errors.data(), s);
    benchmark::DoNotOptimize(errors.data());
  }
  state.counters["us_per_image"] = benchmark::Counter(double(state.iterations()) * kImages * 1e-6,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(int64_t(state.iterations()) * kImages);
}
BENCHMARK(BM_Estimate_ModulesOnly)->Unit(benchmark::kMicrosecond);

// One image per call; with ->Threads(2) two callers share the machine.
void BM_Estimate_Single(benchmark::State& state) {
  const ModuleBank& bank = Bank();
  state.SetLabel(ProjectionKernelName());
  constexpr size_t kDistinct = 64;
  std::vector<uint8_t> images = RandomImages(kDistinct, 4 + state.thread_index());
  EstimateOptions o;
  o.threads = 1;
  Estimates out;
  size_t i = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    bank.EstimateInto(images.data() + (i++ % kDistinct) * kPixels, 1, o, &out);
    benchmark::DoNotOptimize(out.angles.data());
  }
  // Process CPU over all callers (counters are summed over threads, so only
  // the first reports; the callers run about equally many iterations).
  if (state.thread_index() == 0)
    SetCpuPerImage(state, ProcessCpuSeconds() - cpu0, double(state.iterations()) * state.threads());
  state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(BM_Estimate_Single)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace grasptune
