#include "nn/optimizer.h"

#include <cmath>

#include <fmt/format.h>

#include "nn/optimizers.h"
#include "util/error.h"

namespace grasptune {

const char* OptimizerTypeToString(OptimizerType t) {
  switch (t) {
    case OptimizerType::kRprop: return "rprop";
    case OptimizerType::kScg: return "scg";
    case OptimizerType::kAdam: return "adam";
  }
  return "unknown";
}

OptimizerType StringToOptimizerType(const std::string& s) {
  for (OptimizerType t : {OptimizerType::kRprop, OptimizerType::kScg, OptimizerType::kAdam})
    if (s == OptimizerTypeToString(t)) return t;
  Fail("unknown optimizer '{}' (expected rprop, scg or adam)", s);
}

const char* TerminationToString(Termination t) {
  switch (t) {
    case Termination::kMaxIterations: return "max_iterations";
    case Termination::kGradientTolerance: return "gradient_tolerance";
    case Termination::kFunctionTolerance: return "function_tolerance";
    case Termination::kEarlyStopping: return "early_stopping";
    case Termination::kUserRequested: return "user_requested";
    case Termination::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

bool OptimizerOptions::IsValid(std::string* error) const {
  auto bad = [error](std::string msg) {
    if (error) *error = std::move(msg);
    return false;
  };
  if (max_iterations < 0) return bad(fmt::format("max_iterations must be >= 0 (got {})", max_iterations));
  if (!(gradient_tolerance >= 0)) return bad("gradient_tolerance must be >= 0");
  if (!(function_tolerance >= 0)) return bad("function_tolerance must be >= 0");
  if (patience < 0) return bad(fmt::format("patience must be >= 0 (got {})", patience));
  if (validation_every < 1) return bad(fmt::format("validation_every must be >= 1 (got {})", validation_every));
  if (batch_size < 1) return bad(fmt::format("batch_size must be >= 1 (got {})", batch_size));
  if (!(learning_rate > 0)) return bad("learning_rate must be > 0");
  if (!(rprop_delta0 > 0) || !(rprop_delta_min >= 0) || !(rprop_delta_max >= rprop_delta0) ||
      rprop_delta_min > rprop_delta0)
    return bad(fmt::format("rprop steps must satisfy 0 <= delta_min <= delta0 <= delta_max (got {}, {}, {})",
                           rprop_delta_min, rprop_delta0, rprop_delta_max));
  return true;
}

std::string TrainingSummary::BriefReport() const {
  std::string s = fmt::format("{}: {} after {} iterations, loss {:.6g} -> {:.6g}", optimizer,
                              TerminationToString(termination), iterations, initial_loss, final_loss);
  if (std::isfinite(best_validation_loss))
    s += fmt::format(", best validation {:.6g} at iteration {}", best_validation_loss, best_iteration);
  s += fmt::format(", {:.3f} s, seed {}", seconds, seed);
  return s;
}

std::unique_ptr<Optimizer> MakeOptimizer(OptimizerType type) {
  switch (type) {
    case OptimizerType::kRprop: return std::make_unique<RpropOptimizer>();
    case OptimizerType::kScg: return std::make_unique<ScgOptimizer>();
    case OptimizerType::kAdam: return std::make_unique<AdamOptimizer>();
  }
  Fail("unknown optimizer type {}", static_cast<int>(type));
}

}  // namespace grasptune
