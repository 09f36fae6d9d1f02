#include "experiments/model_evaluation.h"

#include "experiments/results_files.h"
#include "util/error.h"

namespace grasptune {

Evaluation EvaluateModel(const TrainedModel& model, const Dataset& data, const std::string& data_source,
                         const EvaluateRequest& request, const std::string& caller) {
  EstimateOptions options;
  options.threads = request.threads;
  if (request.soft) {
    if (!(*request.soft > 0)) Fail("{}: soft must be a positive temperature, got {}", caller, *request.soft);
    options.soft_combination = true;
    options.temperature = *request.soft;
  }
  std::string why;
  if (!options.IsValid(&why)) Fail("{}: {}", caller, why);
  return EvaluateBank(model.bank, data, data_source, model.Classes(),
                      request.views.empty() ? model.Views() : request.views, options);
}

nlohmann::json EvaluationJson(const Evaluation& ev, const TrainedModel& model, const std::string& data_source,
                              const EvaluateRequest& request) {
  return EvaluationToJson(ev, model.source, data_source, request.paper, request.soft.value_or(0));
}

}  // namespace grasptune
