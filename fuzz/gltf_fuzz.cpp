// Hand models (glTF binary), read by `generate --hand FILE`.
#include "fuzz_input.h"
#include "hand/hand_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = grasptune::fuzz::ScratchFile(data, size, ".glb");
  grasptune::fuzz::ExpectOnlyErrors([&] { grasptune::HandModel::Load(path); });
  return 0;
}
