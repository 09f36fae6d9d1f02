#pragma once
// A trained model evaluated on the test actions it recorded, as `grasptune
// eval`, Python's grasptune.evaluate and the C++ API's Evaluate do it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/dataset.h"
#include "experiments/bank_builder.h"
#include "model/trained_model.h"

namespace grasptune {

struct EvaluateRequest {
  std::vector<double> views;  // test view azimuths; empty: the model's module views
  std::optional<double> soft;  // softmax(-err / T) combination of every module (T > 0)
  std::string paper;           // "", or DA-TEST, DV-TEST-1, DV-TEST-2: the paper's figures beside each row
  int threads = 0;
};

// Every test frame of the model's classes seen from the request's views;
// Error naming the data set when none matches, or `caller` for a bad request.
Evaluation EvaluateModel(const TrainedModel& model, const Dataset& data, const std::string& data_source,
                         const EvaluateRequest& request, const std::string& caller = "evaluate");
// What `grasptune eval --json` writes (results_files.h: EvaluationToJson).
nlohmann::json EvaluationJson(const Evaluation& ev, const TrainedModel& model, const std::string& data_source,
                              const EvaluateRequest& request);

}  // namespace grasptune
