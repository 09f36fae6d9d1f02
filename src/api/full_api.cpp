// The full API (include/grasptune/grasptune.h): data sets, training and the
// paper's experiments, over the library's own stages.
#include "api/api_impl.h"
#include "dataset/dataset.h"
#include "dataset/dataset_presets.h"
#include "dataset/generator.h"
#include "experiments/bank_builder.h"
#include "experiments/experiment.h"
#include "experiments/presets.h"
#include "experiments/model_evaluation.h"
#include "experiments/train_request.h"
#include "reproduce/reproduce.h"
#include "util/json_text.h"
#include "grasp/grasp_table_json.h"
#include "grasptune/grasptune.h"

namespace grasptune::api {

struct DataSet::Impl {
  Dataset data;
  std::string source;
};

DataSet::DataSet(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DataSet::DataSet(DataSet&&) noexcept = default;
DataSet& DataSet::operator=(DataSet&&) noexcept = default;
DataSet::~DataSet() = default;
std::size_t DataSet::size() const { return impl_->data.size(); }
int DataSet::width() const { return impl_->data.width; }
int DataSet::height() const { return impl_->data.height; }
const std::uint8_t* DataSet::images() const { return impl_->data.images.data(); }
const float* DataSet::joints() const { return impl_->data.joints.data(); }
const std::int32_t* DataSet::grasp_class() const { return impl_->data.grasp_class.data(); }
const float* DataSet::view_azimuth_deg() const { return impl_->data.view_azimuth_deg.data(); }
const float* DataSet::view_elevation_deg() const { return impl_->data.view_elevation_deg.data(); }
const std::int32_t* DataSet::action() const { return impl_->data.action.data(); }
const std::int32_t* DataSet::frame() const { return impl_->data.frame.data(); }
std::vector<std::string> DataSet::class_names() const { return impl_->data.class_names; }
std::string DataSet::source() const { return impl_->source; }

namespace {

DataSet Wrap(Dataset data, std::string source) {
  auto impl = std::make_unique<DataSet::Impl>();
  impl->data = std::move(data);
  impl->source = std::move(source);
  return DataSet(std::move(impl));
}

BankSpec SpecFrom(const TrainSettings& s) { return ToBankSpec(s); }

std::vector<ExperimentGroup> Groups(const std::vector<GroupMetrics>& groups) {
  std::vector<ExperimentGroup> out;
  for (const GroupMetrics& g : groups)
    out.push_back({g.grasp_class, g.view, g.frames, g.rms, g.enorm_mean, g.esel_pct.value_or(-1), g.mae_deg});
  return out;
}

}  // namespace

DataSet Generate(const GenerateSettings& s) {
  return Translate([&] {
    GenerateOptions o = DatasetPreset(s.dataset);
    if (!s.classes.empty()) o.classes = s.classes;
    if (!s.azimuths_deg.empty()) o.azimuths_deg = s.azimuths_deg;
    if (!s.elevations_deg.empty()) o.elevations_deg = s.elevations_deg;
    if (s.actions > 0) o.actions = s.actions;
    if (s.frames > 0) o.action.frames = s.frames;
    if (s.width > 0) o.render.width = s.width;
    if (s.height > 0) o.render.height = s.height;
    if (s.seed >= 0) o.seed = std::uint64_t(s.seed);
    o.threads = s.threads;
    if (!s.grasp_table.empty()) o.grasp_table = std::make_shared<const GraspTable>(LoadGraspTable(s.grasp_table));
    std::string why;
    if (!o.IsValid(&why)) Fail("generate: {}", why);
    return Wrap(GenerateDataset(o), "<generated>");
  });
}

DataSet ReadDataSet(const std::string& path) {
  return Translate([&] { return Wrap(ReadDataset(path), path); });
}

void WriteDataSet(const std::string& path, const DataSet& data) {
  Translate([&] { WriteDataset(path, data.impl().data); });
}

Model Train(const DataSet& data, const TrainSettings& settings) {
  return Translate([&] {
    const BankSpec spec = SpecFrom(settings);
    return Model(std::make_unique<Model::Impl>(
        Model::Impl{WrapTrainedModel(BuildBank(data.impl().data, data.impl().source, spec), "<trained>")}));
  });
}

ExperimentReport RunExperiment(const DataSet& data, const std::string& name, const TrainSettings& settings) {
  return Translate([&] {
    const BankSpec spec = SpecFrom(settings);
    std::string known;
    for (const ExperimentSpec& e : ExperimentsForViews(spec.views, spec.classes)) {
      known += (known.empty() ? "" : ", ") + e.name;
      if (e.name != name) continue;
      ExperimentOptions options;
      options.split = spec.split;
      options.seed = spec.seed;
      options.components = spec.components;
      options.train = spec.train;
      const ExperimentResult r = grasptune::RunExperiment(data.impl().data, data.impl().source, e, options);
      ExperimentReport report;
      report.name = name;
      report.seconds = r.seconds;
      report.groups = Groups(r.eval.groups);
      return report;
    }
    Fail("unknown experiment '{}' for views and classes given (known: {})", name, known);
  });
}

EvaluationReport Evaluate(const Model& model, const DataSet& data, const EvaluateSettings& settings) {
  return Translate([&] {
    EvaluateRequest request;
    request.views = settings.views;
    if (settings.soft_temperature != 0) request.soft = settings.soft_temperature;
    request.paper = settings.paper;
    request.threads = settings.threads;
    const TrainedModel& m = model.impl().model;
    const Evaluation ev = EvaluateModel(m, data.impl().data, data.impl().source, request);
    EvaluationReport report;
    report.groups = Groups(ev.groups);
    report.frames = ev.predictions.size();
    report.json = DumpJson(EvaluationJson(ev, m, data.impl().source, request), 2) + "\n";
    return report;
  });
}

ReproduceReport Reproduce(const ReproduceSettings& s, const std::function<void(const std::string&)>& progress,
                          const std::function<bool()>& cancelled) {
  return Translate([&] {
    const ReproduceSummary summary = grasptune::Reproduce(s, [&](const ReproduceEvent& e) {
      if (progress && e.kind != ReproduceEvent::Kind::kGenerating) progress(e.text);
    }, cancelled);
    ReproduceReport report;
    report.seconds = summary.seconds;
    report.runs_reused = summary.runs_reused;
    report.runs_computed = summary.runs_computed;
    report.written = summary.written;
    report.tables = summary.tables;
    report.results_json = DumpJson(summary.results, 1) + "\n";
    return report;
  });
}

}  // namespace grasptune::api
