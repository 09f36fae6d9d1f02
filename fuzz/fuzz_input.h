#pragma once
// What every harness shares: readers that take a path get the fuzzer's bytes
// through a per-process scratch file, and only grasptune::Error (the clear,
// named failure every reader promises) counts as an expected outcome. Any
// other exception escapes and libFuzzer reports it as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "util/error.h"

namespace grasptune::fuzz {

inline std::filesystem::path ScratchFile(const uint8_t* data, size_t size, const char* extension) {
  const char* dir = std::getenv("TMPDIR");
  std::filesystem::path p = std::filesystem::path(dir ? dir : "/tmp") /
                            ("grasptune-fuzz-" + std::to_string(getpid()) + extension);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return p;
}

template <typename F>
void ExpectOnlyErrors(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace grasptune::fuzz
