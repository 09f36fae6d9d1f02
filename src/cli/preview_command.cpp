#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the preview command lands; replaced by its real implementation.
void AddPreviewCommand(CLI::App& app) {
  app.add_subcommand("preview", "(not built yet)")->callback([] { Fail("'preview' is not available in this build yet"); });
}
}  // namespace grasptune
