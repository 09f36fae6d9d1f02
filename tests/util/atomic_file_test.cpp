#include "util/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

fs::path TestDir(const std::string& name) {
  fs::path dir = test_support::TestTempDir() / name;
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesAndReplaces) {
  const fs::path dir = TestDir("ok");
  const fs::path target = dir / "out.bin";
  WriteFileAtomic(target, "first");
  WriteFileAtomic(target, "second");
  EXPECT_EQ(ReadFile(target, "file"), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// A full disk, as the file-size limit makes it: every write past the limit
// (0 here) fails with EFBIG. A small write only reaches the file at flush or
// close, so an unchecked close would rename the failed temporary onto the
// target.
TEST(AtomicFile, FullDiskIsAnErrorAndCommitsNothing) {
  const fs::path dir = TestDir("full");
  const fs::path target = dir / "out.bin";
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);  // the write fails instead of ending the process
  for (const std::string& bytes : {std::string("small"), std::string(1 << 20, 'x')}) {
    rlimit none = old;
    none.rlim_cur = 0;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &none), 0);
    EXPECT_THROW(WriteFileAtomic(target, bytes), Error) << bytes.size() << " bytes";
    ::setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_FALSE(fs::exists(target)) << "a failed write was committed";
    EXPECT_TRUE(fs::is_empty(dir)) << "the temporary was left behind";
  }
  ::signal(SIGXFSZ, old_handler);
  fs::remove_all(dir);
}

// Temporary names are made by mkstemp: two writers of one target at once
// (two threads, two processes) never share a temporary; each is removed
// unless committed, and a committed file has the permissions the umask
// gives (mkstemp's 0600 is not kept).
TEST(AtomicFile, TemporariesAreUniqueAndOutputsGetTheUmasksMode) {
  const fs::path dir = TestDir("names");
  const fs::path target = dir / "out.bin";
  {
    AtomicFile a(target), b(target);
    EXPECT_NE(a.temp_path(), b.temp_path());
    EXPECT_EQ(a.temp_path().parent_path(), dir);
    EXPECT_EQ(a.temp_path().filename().string().rfind("out.bin.tmp-", 0), 0u) << a.temp_path();
    EXPECT_TRUE(fs::exists(a.temp_path()) && fs::exists(b.temp_path()));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const mode_t old = ::umask(027);
  WriteFileAtomic(target, "x");
  ::umask(old);
  EXPECT_EQ(fs::status(target).permissions(), fs::perms(0640));
  fs::remove_all(dir);
}

TEST(AtomicFile, AFolderThatIsNotThereIsAnErrorNamingIt) {
  const fs::path target = TestDir("gone") / "no" / "out.bin";
  try {
    AtomicFile f(target);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grasptune
