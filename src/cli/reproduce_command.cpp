#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the reproduce command lands; replaced by its real implementation.
void AddReproduceCommand(CLI::App& app) {
  app.add_subcommand("reproduce", "(not built yet)")->callback([] { Fail("'reproduce' is not available in this build yet"); });
}
}  // namespace grasptune
