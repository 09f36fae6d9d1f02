// Data set files (HDF5), read as `train`, `eval`, `stats` and `preview` do.
#include "dataset/dataset.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = grasptune::fuzz::ScratchFile(data, size, ".h5");
  grasptune::fuzz::ExpectOnlyErrors([&] { grasptune::ReadDataset(path); });
  return 0;
}
