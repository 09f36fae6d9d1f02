#include "util/loaded_objects.h"

#include <link.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <system_error>

namespace grasptune {
namespace fs = std::filesystem;
namespace {

// The loader names the executable "" (and the vDSO by a name with no file).
fs::path Resolve(const char* name) {
  std::error_code ec;
  const fs::path p = (name == nullptr || name[0] == '\0') ? fs::path("/proc/self/exe") : fs::path(name);
  fs::path real = fs::canonical(p, ec);
  if (ec) return {};
  return real;
}

struct Search {
  uintptr_t address = 0;
  const char* name = nullptr;
  bool found = false;
};

int FindAddress(dl_phdr_info* info, size_t, void* data) {
  auto* s = static_cast<Search*>(data);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_LOAD) continue;
    const uintptr_t start = info->dlpi_addr + ph.p_vaddr;
    if (s->address >= start && s->address < start + ph.p_memsz) {
      s->name = info->dlpi_name;
      s->found = true;
      return 1;
    }
  }
  return 0;
}

int Collect(dl_phdr_info* info, size_t, void* data) {
  auto* out = static_cast<std::vector<fs::path>*>(data);
  fs::path p = Resolve(info->dlpi_name);
  if (!p.empty() && std::find(out->begin(), out->end(), p) == out->end()) out->push_back(std::move(p));
  return 0;
}

}  // namespace

fs::path ObjectContaining(const void* address) {
  Search s;
  s.address = reinterpret_cast<uintptr_t>(address);
  dl_iterate_phdr(FindAddress, &s);
  return s.found ? Resolve(s.name) : fs::path();
}

std::vector<fs::path> LoadedObjects() {
  std::vector<fs::path> out;
  dl_iterate_phdr(Collect, &out);  // the executable comes first
  return out;
}

}  // namespace grasptune
