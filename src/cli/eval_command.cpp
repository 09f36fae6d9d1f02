#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the eval command lands; replaced by its real implementation.
void AddEvalCommand(CLI::App& app) {
  app.add_subcommand("eval", "(not built yet)")->callback([] { Fail("'eval' is not available in this build yet"); });
}
}  // namespace grasptune
