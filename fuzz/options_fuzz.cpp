// The option parsers behind --views/--azimuths (ranges and lists), --size and
// --split. The first byte picks the parser; the rest is the option's text.
#include "cli/cli.h"
#include "experiments/split.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  grasptune::fuzz::ExpectOnlyErrors([&] {
    switch (data[0] % 4) {
      case 0: grasptune::ParseRange(text, "--views"); break;
      case 1: grasptune::ParseSize(text, "--size"); break;
      case 2: grasptune::ParseSplit(text, "--split"); break;
      default: grasptune::SplitList(text); break;
    }
  });
  return 0;
}
