#include "util/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "util/error.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

fs::path TestDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / fmt::format("grasptune_atomic_{}_{}", name, long(::getpid()));
  fs::remove_all(dir);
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

// A full disk: the temporary is a link to /dev/full, where every write fails
// with ENOSPC. A small write only reaches the device at flush or close, so
// an unchecked close would rename the failed temporary onto the target.
TEST(AtomicFile, FullDiskIsAnErrorAndCommitsNothing) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path dir = TestDir("full");
  const fs::path target = dir / "out.bin";
  fs::path temp = target;
  temp += fmt::format(".tmp-{}", long(::getpid()));  // AtomicFile's temporary name
  for (const std::string& bytes : {std::string("small"), std::string(1 << 20, 'x')}) {
    fs::create_symlink("/dev/full", temp);
    EXPECT_THROW(WriteFileAtomic(target, bytes), Error) << bytes.size() << " bytes";
    EXPECT_FALSE(fs::exists(fs::symlink_status(target))) << "a failed write was committed";
    EXPECT_FALSE(fs::exists(fs::symlink_status(temp))) << "the temporary was left behind";
    std::error_code ec;
    fs::remove(target, ec);
    fs::remove(temp, ec);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace grasptune
