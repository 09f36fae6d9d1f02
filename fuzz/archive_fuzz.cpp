// Model files: the "system" archive read by `estimate` and `eval`, from bytes.
#include "bank/module_bank.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  grasptune::fuzz::ExpectOnlyErrors([&] {
    grasptune::ModuleBank::LoadFromBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz input");
  });
  return 0;
}
