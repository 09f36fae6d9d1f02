// Data set files (HDF5), read as `train`, `eval`, `stats` and `preview` do,
// but in this process: ReadDataset first tries every file in a child process
// (util/isolated_call.h), which would hide every crash, and the coverage of
// the child's read, from libFuzzer. scripts/fuzz runs this harness in fork
// mode, keeps going after a crash, and then sorts the crashes: those inside
// libhdf5 are contained by the isolated read (checked by a regression test);
// one in grasptune's own code fails the run.
#include <cstdlib>

#include "dataset/dataset.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("GRASPTUNE_NO_ISOLATION", "1", 0);  // GRASPTUNE_NO_ISOLATION=0 fuzzes the isolated read
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = grasptune::fuzz::ScratchFile(data, size, ".h5");
  grasptune::fuzz::ExpectOnlyErrors([&] { grasptune::ReadDataset(path); });
  return 0;
}
