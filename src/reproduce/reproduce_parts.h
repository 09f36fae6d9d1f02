#pragma once
// The parts of Reproduce (reproduce.h): the methods and data sets its
// options name, the cached data sets, and the results.json document.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/generator.h"
#include "experiments/protocol.h"
#include "reproduce/reproduce.h"
#include "reproduce/reproduce_report.h"

namespace grasptune {

// Every (method, preset) the options name, "ablation" expanded; throws on an
// unknown method or preset.
std::vector<MethodSpec> ReproduceMethods(const ReproduceOptions& options);

// The generator options of named data set `name` under the options; throws
// naming the data set when they are not valid.
GenerateOptions ReproduceDatasetOptions(const std::string& name, const ReproduceOptions& options);

// The data set of generator options `g` from <cache>, keyed by a hash of the
// options, the hand mesh's content and the code; generated and cached when
// absent or unusable.
ReproduceDataset LoadReproduceDataset(const std::string& name, const GenerateOptions& g,
                                      const ReproduceOptions& options, const ReproduceProgress& progress);

// results.json (docs/data-format.md) of a finished run.
nlohmann::json ReproduceResultsJson(const ReproduceOptions& options, const ProtocolOptions& protocol,
                                    double seconds, const std::vector<ReproduceDataset>& datasets,
                                    const std::vector<ReproduceEntry>& entries);

}  // namespace grasptune
