#pragma once
// The insides of the public API's handles (include/grasptune/), shared by the
// inference and the full library.
#include <string>
#include <utility>

#include "model/trained_model.h"
#include "cpu_baseline_check.h"
#include "grasptune/model.h"
#include "util/error.h"

namespace grasptune::api {

struct Model::Impl {
  TrainedModel model;  // as the command line and the Python module hold it
};

// Runs `f`, turning grasptune's internal Error into the public one; on a CPU
// below the baseline runs nothing and throws the check's message
// (cpu_baseline_check.h).
template <typename F>
auto Translate(F&& f) -> decltype(f()) {
  if (const char* cpu = CpuBaselineFailure()) throw Error(cpu);
  try {
    return f();
  } catch (const grasptune::Error& e) {
    throw Error(e.what());
  }
}

}  // namespace grasptune::api
