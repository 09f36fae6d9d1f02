#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the generate command lands; replaced by its real implementation.
void AddGenerateCommand(CLI::App& app) {
  app.add_subcommand("generate", "(not built yet)")->callback([] { Fail("'generate' is not available in this build yet"); });
}
}  // namespace grasptune
