// The check that stops a binary on a CPU below the x86-64-v3 baseline.
#include "cpu_baseline_check.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace grasptune {
namespace {

TEST(CpuBaseline, ThisCpuHasIt) {
  // This binary would not have got here otherwise.
  EXPECT_EQ(MissingBaselineFeatures(), 0u);
}

TEST(CpuBaseline, NoMessageWhenNothingIsMissing) {
  char buf[64] = "x";
  EXPECT_EQ(FormatBaselineMessage(0, buf, sizeof buf), 0u);
  EXPECT_STREQ(buf, "");
}

TEST(CpuBaseline, MessageNamesWhatIsMissing) {
  char buf[512];
  const unsigned missing = (1u << 0) | (1u << 1) | (1u << 4);
  const size_t n = FormatBaselineMessage(missing, buf, sizeof buf);
  const std::string s = buf;
  EXPECT_EQ(n, s.size());
  EXPECT_EQ(s.rfind("grasptune was built for x86-64-v3 (AVX2, FMA); this CPU lacks AVX2, FMA, BMI2.", 0), 0u) << s;
  EXPECT_NE(s.find("GRASPTUNE_NATIVE=ON"), std::string::npos) << s;
}

TEST(CpuBaseline, EveryFeatureHasAName) {
  for (int i = 0; i < kNumBaselineFeatures; ++i) EXPECT_STRNE(BaselineFeatureName(i), "?") << i;
}

TEST(CpuBaseline, ShortBufferIsTruncatedAndTerminated) {
  char buf[16];
  const size_t n = FormatBaselineMessage(1u, buf, sizeof buf);
  EXPECT_EQ(n, 15u);
  EXPECT_EQ(std::string(buf), "grasptune was b");
}

// Runs `command` in a shell; its output (both streams) and exit status.
std::string RunShell(const std::string& command, int* status) {
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return "popen failed";
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  *status = pclose(p);
  return out;
}

std::string BesideThisTest(const std::string& name) {
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return name;
  self[len] = '\0';
  std::string dir = self;
  return dir.substr(0, dir.rfind('/') + 1) + name;
}

// A library reports and leaves its host running: a program that uses only
// libgrasptune_inference.so gets grasptune::api::Error with the message.
TEST(CpuBaseline, ALibraryThrowsTheMessageAndItsHostGoesOn) {
  if (!BaselineCheckAtStartup()) GTEST_SKIP() << "no baseline check in this build";
  const std::string program = "'" + BesideThisTest("test_cpu_check_library") + "'";
  int status = 0;
  const std::string out = RunShell("GRASPTUNE_TEST_CPU_LACKS=1 " + program + " 2>&1", &status);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_EQ(out.rfind("api::Error: grasptune was built for x86-64-v3 (AVX2, FMA); this CPU lacks AVX2, FMA.", 0), 0u)
      << out;
  EXPECT_NE(out.find("GRASPTUNE_NATIVE=ON"), std::string::npos) << out;
  EXPECT_NE(out.find("the host goes on"), std::string::npos) << out;
  // And without the pretence the call runs: the missing file is the error.
  const std::string normal = RunShell(program + " 2>&1", &status);
  EXPECT_NE(normal.find("/nonexistent/model.gtm"), std::string::npos) << normal;
  EXPECT_EQ(normal.find("x86-64-v3"), std::string::npos) << normal;
}

// The whole path: this very binary, told to pretend AVX2 and FMA are missing,
// stops before main with the message and status 1.
TEST(CpuBaseline, BinaryStopsBeforeMainWithTheMessage) {
  if (!BaselineCheckAtStartup()) GTEST_SKIP() << "no baseline check in this build";
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  ASSERT_GT(len, 0);
  self[len] = '\0';
  const std::string cmd = "GRASPTUNE_TEST_CPU_LACKS=1 '" + std::string(self) + "' --gtest_list_tests 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 1) << out;
  EXPECT_EQ(out.rfind("grasptune was built for x86-64-v3 (AVX2, FMA); this CPU lacks AVX2, FMA.", 0), 0u) << out;
  EXPECT_EQ(out.find("CpuBaseline."), std::string::npos) << "main ran: " << out;
}

}  // namespace
}  // namespace grasptune
