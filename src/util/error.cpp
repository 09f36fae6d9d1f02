#include "util/error.h"

#include <cstdio>
#include <cstdlib>

namespace grasptune {
void CheckFailed(const char* cond, const char* file, int line) {
  std::fprintf(stderr, "grasptune: internal check failed: %s at %s:%d\n", cond, file, line);
  std::abort();
}
}  // namespace grasptune
