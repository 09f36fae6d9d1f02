#include "bank/training_json.h"

#include <cmath>

#include "util/error.h"

namespace grasptune {
namespace {

// JSON has no NaN; a missing validation loss is written as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
double NumberOr(const nlohmann::json& j, double fallback) { return j.is_number() ? j.get<double>() : fallback; }

Termination TerminationFromString(const std::string& s) {
  for (Termination t : {Termination::kMaxIterations, Termination::kGradientTolerance, Termination::kFunctionTolerance,
                        Termination::kEarlyStopping, Termination::kUserRequested, Termination::kNumericalFailure})
    if (s == TerminationToString(t)) return t;
  Fail("unknown training termination '{}'", s);
}

nlohmann::json GridToJson(const std::vector<GridResult>& grid) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& g : grid)
    a.push_back({{"hidden", g.hidden}, {"kernels", g.kernels}, {"validation_score", Number(g.validation_score)},
                 {"iterations", g.iterations}, {"seconds", g.seconds}});
  return a;
}

std::vector<GridResult> GridFromJson(const nlohmann::json& a) {
  std::vector<GridResult> grid;
  for (const auto& g : a) {
    GridResult r;
    r.hidden = g.at("hidden");
    r.kernels = g.at("kernels");
    r.validation_score = NumberOr(g.at("validation_score"), INFINITY);
    r.iterations = g.at("iterations");
    r.seconds = g.at("seconds");
    grid.push_back(r);
  }
  return grid;
}

}  // namespace

nlohmann::json TrainingSummaryToJson(const TrainingSummary& s) {
  return {{"optimizer", s.optimizer},
          {"termination", TerminationToString(s.termination)},
          {"iterations", s.iterations},
          {"initial_loss", Number(s.initial_loss)},
          {"final_loss", Number(s.final_loss)},
          {"best_validation_loss", Number(s.best_validation_loss)},
          {"best_iteration", s.best_iteration},
          {"seconds", s.seconds},
          {"seed", s.seed}};
}

TrainingSummary TrainingSummaryFromJson(const nlohmann::json& j) {
  TrainingSummary s;
  s.optimizer = j.at("optimizer");
  s.termination = TerminationFromString(j.at("termination"));
  s.iterations = j.at("iterations");
  s.initial_loss = NumberOr(j.at("initial_loss"), NAN);
  s.final_loss = NumberOr(j.at("final_loss"), NAN);
  s.best_validation_loss = NumberOr(j.at("best_validation_loss"), NAN);
  s.best_iteration = j.at("best_iteration");
  s.seconds = j.at("seconds");
  s.seed = j.at("seed");
  return s;
}

nlohmann::json SelectionToJson(const ModuleSelection& s) {
  return {{"mdn_grid", GridToJson(s.mdn_grid)},
          {"mlp_grid", GridToJson(s.mlp_grid)},
          {"mdn_choice", s.mdn_choice},
          {"mlp_choice", s.mlp_choice},
          {"mdn_summary", TrainingSummaryToJson(s.mdn_summary)},
          {"mlp_summary", TrainingSummaryToJson(s.mlp_summary)},
          {"train_frames", s.train_frames},
          {"validation_frames", s.validation_frames}};
}

ModuleSelection SelectionFromJson(const nlohmann::json& j, const std::string& source) {
  try {
    ModuleSelection s;
    s.mdn_grid = GridFromJson(j.at("mdn_grid"));
    s.mlp_grid = GridFromJson(j.at("mlp_grid"));
    s.mdn_choice = j.at("mdn_choice");
    s.mlp_choice = j.at("mlp_choice");
    s.mdn_summary = TrainingSummaryFromJson(j.at("mdn_summary"));
    s.mlp_summary = TrainingSummaryFromJson(j.at("mlp_summary"));
    s.train_frames = j.at("train_frames");
    s.validation_frames = j.at("validation_frames");
    return s;
  } catch (const nlohmann::json::exception& e) {
    Fail("{}: malformed module selection record ({})", source, e.what());
  }
}

}  // namespace grasptune
