// The shared test helpers (tests/common/test_support.h) do what the tests
// rely on.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

TEST(TestSupport, EachTempDirIsFreshAndGoesWithItsContent) {
  fs::path first;
  {
    test_support::TempDir a, b;
    EXPECT_NE(a.path(), b.path());
    EXPECT_TRUE(fs::is_directory(a.path()) && fs::is_empty(a.path()));
    EXPECT_NE(a.path().filename().string().find("TestSupport.EachTempDirIsFreshAndGoesWithItsContent"),
              std::string::npos);
    std::ofstream(a / "x") << "x";
    first = a.path();
  }
  EXPECT_FALSE(fs::exists(first));
  EXPECT_EQ(test_support::TestTempDir(), test_support::TestTempDir());  // one per test
}

TEST(TestSupport, ErrorOfGivesTheMessageOrNothing) {
  EXPECT_EQ(test_support::ErrorOf([] { Fail("file '{}' is bad", "x"); }), "file 'x' is bad");
  EXPECT_EQ(test_support::ErrorOf([] {}), "");
}

TEST(TestSupport, TheThreadCountComesBackAfterAnException) {
  const int before = omp_get_max_threads();
  try {
    const test_support::ScopedThreadCount one(before + 3);
    EXPECT_EQ(omp_get_max_threads(), before + 3);
    throw std::runtime_error("leave early");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(omp_get_max_threads(), before);
}

void RequireWhatIsMissing() { GT_REQUIRE(false, "tool x not available"); }

TEST(TestSupport, AMissingRequirementFailsUnderCi) {
  const char* old = std::getenv("CI");
  const std::string saved = old ? old : "";
  ::setenv("CI", "true", 1);
  EXPECT_FATAL_FAILURE(RequireWhatIsMissing(), "tool x not available (a requirement under CI=true, not a skip)");
  if (old)
    ::setenv("CI", saved.c_str(), 1);
  else
    ::unsetenv("CI");
}

}  // namespace
}  // namespace grasptune
