#pragma once
// grasptune's full API: the synthetic data set (generate, read, write),
// training a model, and the paper's experiments; with the inference API of
// grasptune/model.h. Link grasptune::grasptune.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "grasptune/model.h"
#include "grasptune/reproduce_settings.h"
#include "grasptune/train_settings.h"

namespace grasptune::api {

// Frames with their joint angles and labels; the command line's HDF5 file.
class DataSet {
 public:
  std::size_t size() const;
  int width() const;
  int height() const;
  const std::uint8_t* images() const;  // size x height x width
  const float* joints() const;         // size x 16, degrees
  const std::int32_t* grasp_class() const;  // size, index into class_names()
  const float* view_azimuth_deg() const;
  const float* view_elevation_deg() const;
  const std::int32_t* action() const;
  const std::int32_t* frame() const;
  std::vector<std::string> class_names() const;
  std::string source() const;  // the file it was read from, or "<generated>"

  DataSet(DataSet&&) noexcept;
  DataSet& operator=(DataSet&&) noexcept;
  ~DataSet();
  struct Impl;
  explicit DataSet(std::unique_ptr<Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// As `grasptune generate`: the named data set, with every field set here
// (non-empty, non-zero, seed >= 0) taking the place of its value.
struct GenerateSettings {
  std::string dataset = "paper";  // or "varied"
  std::vector<std::string> classes;
  std::vector<double> azimuths_deg, elevations_deg;
  int actions = 0, frames = 0, width = 0, height = 0;
  std::int64_t seed = -1;
  int threads = 0;
  // A JSON grasp table (docs/grasp-tables.md) whose classes add to or
  // replace the built-in ones; empty: the built-in classes only.
  std::string grasp_table;
};
DataSet Generate(const GenerateSettings& settings);
DataSet ReadDataSet(const std::string& path);
void WriteDataSet(const std::string& path, const DataSet& data);  // atomic

Model Train(const DataSet& data, const TrainSettings& settings);

// One of the paper's experiments ("DA-TEST", "DV-TEST-1", "DV-TEST-2") over
// settings.views and settings.classes: trains its bank (PCA features; the
// split, seed, components, preset and quick of `settings`) on the data set
// and evaluates it on the test actions.
struct ExperimentGroup {
  std::string grasp_class;
  double view_azimuth_deg = 0;
  int frames = 0;
  double rms = 0, enorm_mean = 0;
  double esel_pct = -1;  // -1 where E_SEL does not apply
  double mae_deg = 0;    // mean absolute angle error over frames and the 16 angles
};
struct ExperimentReport {
  std::string name;
  std::vector<ExperimentGroup> groups;
  double seconds = 0;
};
ExperimentReport RunExperiment(const DataSet& data, const std::string& name, const TrainSettings& settings);

// As `grasptune eval`: the model on the test actions it recorded, per (class,
// view) of its classes and `views` (empty: its module views).
struct EvaluateSettings {
  std::vector<double> views;
  double soft_temperature = 0;  // > 0: softmax(-err / T) combination of every module
  std::string paper;            // "", DA-TEST, DV-TEST-1, DV-TEST-2: the paper's figures in json
  int threads = 0;
};
struct EvaluationReport {
  std::vector<ExperimentGroup> groups;
  std::size_t frames = 0;
  std::string json;  // what `grasptune eval --json` writes (docs/data-format.md)
};
EvaluationReport Evaluate(const Model& model, const DataSet& data, const EvaluateSettings& settings = {});

// As `grasptune reproduce`, option for option: the named data sets (cached),
// the paper's experiments repeated over action splits with every method;
// writes results.json, the predictions CSVs, report.md and its pictures into
// `out` exactly as the command does.
// The options: ReproduceSettings (grasptune/reproduce_settings.h).
struct ReproduceReport {
  double seconds = 0;
  long runs_reused = 0, runs_computed = 0;
  std::vector<std::string> written;  // relative to out
  std::vector<std::string> tables;   // per (data set, experiment), as the command prints them
  std::string results_json;          // what results.json holds
};
// progress(line) receives the command's progress lines; cancelled() is
// asked between steps: true stops the run with an Error (finished runs stay
// in the cache, no results.json is written).
ReproduceReport Reproduce(const ReproduceSettings& settings,
                          const std::function<void(const std::string&)>& progress = nullptr,
                          const std::function<bool()>& cancelled = nullptr);

}  // namespace grasptune::api
