#pragma once
// The program files this process runs: the executable and every shared
// object the dynamic loader mapped (dl_iterate_phdr). For finding files
// installed beside a library (the isolated reader's helper program) and for
// naming the code that computed a cached result.
#include <filesystem>
#include <vector>

namespace grasptune {

// The file (absolute, symbolic links resolved) of the executable or shared
// object whose code holds `address`; empty if none does.
std::filesystem::path ObjectContaining(const void* address);

// Every object mapped in this process, the executable first, each once,
// absolute with symbolic links resolved; objects without a file (the vDSO)
// are left out.
std::vector<std::filesystem::path> LoadedObjects();

}  // namespace grasptune
