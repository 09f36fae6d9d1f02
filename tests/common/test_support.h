#pragma once
// Helpers shared by the GoogleTest programs (header only; each includes it as
// "../common/test_support.h"): a fresh temporary folder per test, the
// message of an Error, a thread count restored however a test ends.
#include <gtest/gtest.h>
#include <omp.h>
#include <stdlib.h>

#include <cstdlib>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <system_error>

#include "util/error.h"

namespace grasptune::test_support {

// A folder of its own for the running test: made by mkdtemp under the
// temporary folder ($TMPDIR), named after the test, so that tests run at
// once (ctest -j, two build trees, two users) never share a file. Removed,
// with what it holds, when the object goes.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "grasptune";
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests
    std::string pattern = (std::filesystem::temp_directory_path() / ("gt-" + name + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The running test's own TempDir, made at its first use in the test and
// removed when the program ends.
inline const std::filesystem::path& TestTempDir() {
  static std::map<std::string, std::unique_ptr<TempDir>> dirs;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string key = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  auto& dir = dirs[key];
  if (!dir) dir = std::make_unique<TempDir>();
  return dir->path();
}

// What `f` threw as grasptune::Error; "" when it threw nothing.
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// OpenMP's thread count for a scope: restored when it ends, also when an
// assertion or an exception leaves it early.
class ScopedThreadCount {
 public:
  explicit ScopedThreadCount(int threads) : saved_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ScopedThreadCount() { omp_set_num_threads(saved_); }
  ScopedThreadCount(const ScopedThreadCount&) = delete;
  ScopedThreadCount& operator=(const ScopedThreadCount&) = delete;
  void Set(int threads) const { omp_set_num_threads(threads); }

 private:
  int saved_;
};

// Whether the tests run under CI (CI=true, as CI services set it): there a
// missing requirement is a failure, not a skip.
inline bool InCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

}  // namespace grasptune::test_support

// Skips the test when `cond` does not hold (a tool the test needs is
// missing), naming `why`; fails it instead under CI=true, so that a CI
// machine that lost the tool does not pass by skipping.
#define GT_REQUIRE(cond, why)                                                   \
  do {                                                                          \
    if (!(cond)) {                                                              \
      if (::grasptune::test_support::InCi())                                    \
        GTEST_FAIL() << why << " (a requirement under CI=true, not a skip)";    \
      else                                                                      \
        GTEST_SKIP() << why;                                                    \
    }                                                                           \
  } while (0)
