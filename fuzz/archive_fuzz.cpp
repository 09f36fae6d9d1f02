// Model files: the "system" archive read by `estimate` and `eval`, from bytes,
// then its metadata read into typed fields as every caller reads it
// (model/model_info.h): both may fail only with grasptune::Error.
#include "bank/module_bank.h"
#include "fuzz_input.h"
#include "model/trained_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  grasptune::fuzz::ExpectOnlyErrors([&] {
    grasptune::WrapTrainedModel(
        grasptune::ModuleBank::LoadFromBytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz input"),
        "fuzz input");
  });
  return 0;
}
