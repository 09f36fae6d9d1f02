#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the stats command lands; replaced by its real implementation.
void AddStatsCommand(CLI::App& app) {
  app.add_subcommand("stats", "(not built yet)")->callback([] { Fail("'stats' is not available in this build yet"); });
}
}  // namespace grasptune
