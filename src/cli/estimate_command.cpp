#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the estimate command lands; replaced by its real implementation.
void AddEstimateCommand(CLI::App& app) {
  app.add_subcommand("estimate", "(not built yet)")->callback([] { Fail("'estimate' is not available in this build yet"); });
}
}  // namespace grasptune
