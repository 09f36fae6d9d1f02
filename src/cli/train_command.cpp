#include "cli/cli.h"
#include "util/error.h"

namespace grasptune {
// Placeholder until the train command lands; replaced by its real implementation.
void AddTrainCommand(CLI::App& app) {
  app.add_subcommand("train", "(not built yet)")->callback([] { Fail("'train' is not available in this build yet"); });
}
}  // namespace grasptune
