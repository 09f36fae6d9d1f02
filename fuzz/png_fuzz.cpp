// Input images of `estimate` (PNG).
#include "fuzz_input.h"
#include "util/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = grasptune::fuzz::ScratchFile(data, size, ".png");
  grasptune::fuzz::ExpectOnlyErrors([&] { grasptune::ReadPngGray(path); });
  return 0;
}
