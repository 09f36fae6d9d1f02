#pragma once
// Errors that reach the user. Thrown at the boundary where input enters, with
// the name of the input at fault; the CLI prints what() and exits non-zero.
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace grasptune {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename... Args>
[[noreturn]] void Fail(fmt::format_string<Args...> f, Args&&... args) {
  throw Error(fmt::format(f, std::forward<Args>(args)...));
}

// Internal invariant: aborts loudly (these are bugs, not user errors).
#define GT_CHECK(cond)                                                              \
  do {                                                                              \
    if (!(cond)) ::grasptune::CheckFailed(#cond, __FILE__, __LINE__);               \
  } while (0)
[[noreturn]] void CheckFailed(const char* cond, const char* file, int line);

}  // namespace grasptune
