// Generation throughput: the whole engine (actions, posing, rendering) and the
// HDF5 write, on small configurations that run in seconds.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "dataset/generator.h"

namespace grasptune {
namespace {

GenerateOptions SmallOptions(int threads) {
  GenerateOptions o;
  o.classes = {"PG", "WH"};
  o.azimuths_deg = {-80, 0, 80};
  o.actions = 2;
  o.action.frames = 30;
  o.threads = threads;
  return o;
}

// Frames per second of GenerateDataset (2 classes x 2 actions x 3 views x 30 frames).
void BM_Generate(benchmark::State& state) {
  const GenerateOptions options = SmallOptions(int(state.range(0)));
  long frames = 0;
  for (auto _ : state) {
    GenerateSummary summary;
    Dataset d = GenerateDataset(options, &summary);
    benchmark::DoNotOptimize(d.images.data());
    frames += summary.frames;
  }
  state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Generate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Frames per second of WriteDataset for rendered frames (chunked, deflated).
void BM_WriteDataset(benchmark::State& state) {
  GenerateOptions options = SmallOptions(0);
  options.actions = 6;
  const Dataset d = GenerateDataset(options);
  const auto path = std::filesystem::temp_directory_path() /
                    ("gt_bench_write_" + std::to_string(::getpid()) + ".h5");
  for (auto _ : state) WriteDataset(path, d);
  std::filesystem::remove(path);
  state.counters["frames/s"] =
      benchmark::Counter(double(d.size()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["MB/s"] = benchmark::Counter(double(d.images.size()) * state.iterations() / 1e6,
                                              benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WriteDataset)->Unit(benchmark::kMillisecond)->UseRealTime();

// Reading it back (decompression).
void BM_ReadDataset(benchmark::State& state) {
  GenerateOptions options = SmallOptions(0);
  options.actions = 6;
  const auto path = std::filesystem::temp_directory_path() /
                    ("gt_bench_read_" + std::to_string(::getpid()) + ".h5");
  WriteDataset(path, GenerateDataset(options));
  long frames = 0;
  for (auto _ : state) {
    Dataset d = ReadDataset(path);
    frames += long(d.size());
  }
  std::filesystem::remove(path);
  state.counters["frames/s"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadDataset)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace grasptune
