// grasptune info: what a model file holds (modules, their grid choices and
// training, the features, the split, the data set it was trained on).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "bank/bank_description.h"
#include "bank/module_bank.h"
#include "cli/cli.h"
#include "util/atomic_file.h"
#include "util/json_text.h"

namespace grasptune {
namespace {

struct InfoArgs {
  std::string model, json;
};

void RunInfo(const InfoArgs& a) {
  if (!a.json.empty() && a.json != "-") CheckWritable(a.json, "JSON output");
  const ModuleBank bank = ModuleBank::Load(a.model);
  if (a.json == "-") {
    std::printf("%s\n", DumpJson(DescribeBank(bank), 2).c_str());
    return;
  }
  std::fputs(DescribeBankText(bank, a.model).c_str(), stdout);
  if (!a.json.empty()) {
    WriteFileAtomic(a.json, DumpJson(DescribeBank(bank), 2) + "\n");
    std::printf("info: wrote %s\n", a.json.c_str());
  }
}

}  // namespace

void AddInfoCommand(CLI::App& app) {
  auto a = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Describe a model file: its modules with the grid points tried and kept and how their\n"
              "training ended, the feature extractor, the action split and the data set options.");
  cmd->add_option("model", a->model, "Model file from 'grasptune train'")->required();
  cmd->add_option("--json", a->json, "Also write the description as JSON to this file ('-': JSON on stdout only)");
  cmd->callback([a] { RunInfo(*a); });
}

}  // namespace grasptune
