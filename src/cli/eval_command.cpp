// grasptune eval: the paper's metrics of a trained model on the test actions
// stored in it.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/cli.h"
#include "experiments/model_evaluation.h"
#include "experiments/perturbation.h"
#include "experiments/results_files.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"

namespace grasptune {
namespace {

struct EvalArgs {
  std::string model, data, views, json, csv, paper, perturb;
  double soft = 0;
  int threads = 0;
};

void RunEval(const EvalArgs& a) {
  if (!a.json.empty()) CheckWritable(a.json, "JSON output");
  if (!a.csv.empty()) CheckWritable(a.csv, "CSV output");
  // What ROBUST does to the test frames, with its seed (the noise draws);
  // the name is checked before anything is read.
  const Perturbation* perturb = nullptr;
  if (!a.perturb.empty()) {
    std::string known;
    for (const auto& q : RobustPerturbations()) {
      if (q.name == a.perturb) perturb = &q;
      known += (known.empty() ? "" : ", ") + q.name;
    }
    if (!perturb) Fail("--perturb '{}': unknown perturbation (known: {})", a.perturb, known);
  }
  const TrainedModel model = LoadTrainedModel(a.model);
  Dataset data = ReadDataset(a.data);
  if (perturb) ApplyPerturbation(*perturb, data.images.data(), data.size(), data.width, data.height, 1, a.threads);
  EvaluateRequest request;
  if (!a.views.empty()) request.views = ParseRange(a.views, "--views");
  if (a.soft != 0) request.soft = a.soft;
  request.paper = a.paper;
  request.threads = a.threads;
  const Evaluation ev = EvaluateModel(model, data, a.data, request, "eval");
  std::printf("%s", FormatComparisonTable(a.paper.empty() ? "eval" : a.paper, ev.groups).c_str());
  std::printf("eval: %zu test frames in %.2f s\n", ev.predictions.size(), ev.seconds);
  if (!a.json.empty()) {
    const nlohmann::json j = EvaluationJson(ev, model, a.data, request);
    WriteFileAtomic(a.json, DumpJson(j, 2) + "\n");
    std::printf("eval: wrote %s\n", a.json.c_str());
  }
  if (!a.csv.empty()) {
    WritePredictionsCsv(a.csv, ev.predictions);
    std::printf("eval: wrote %s\n", a.csv.c_str());
  }
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Evaluate a model on the test actions recorded in it: RMS, E_NORM, E_SEL per (class, view),\n"
              "per-joint errors and the selection confusion matrix.");
  cmd->add_option("model", a->model, "Model file from 'grasptune train'")->required();
  cmd->add_option("data", a->data, "Data set (HDF5) holding the test actions")->required();
  cmd->add_option("--views", a->views, "Test view azimuths (default: the model's module views)");
  cmd->add_option("--json", a->json, "Write metrics as JSON");
  cmd->add_option("--csv", a->csv, "Write per-frame predictions as CSV");
  cmd->add_option("--paper", a->paper, "Print the paper's figures of this experiment beside ours (DA-TEST, DV-TEST-1, DV-TEST-2)");
  cmd->add_option("--soft", a->soft, "Soft combination of all modules with this temperature (0: off, the paper's rule)");
  cmd->add_option("--perturb", a->perturb,
                  "Perturb every frame first as ROBUST does (shift-x-3, gamma-1.5, blur-3x3, ...; docs/results.md)");
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)");
  cmd->callback([a] { RunEval(*a); });
}

}  // namespace grasptune
