#include "util/archive.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace grasptune {
namespace {

ArchiveWriter Sample() {
  ArchiveWriter w("demo");
  w.U64("n", 42);
  w.F64("x", -1.5);
  w.Str("name", "hello");
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  w.MatrixD("m", m);
  return w;
}

TEST(Archive, RoundTrip) {
  std::string bytes = Sample().Bytes();
  ArchiveReader r(bytes, "demo", "mem");
  EXPECT_EQ(r.U64("n"), 42u);
  EXPECT_EQ(r.F64("x"), -1.5);
  EXPECT_EQ(r.Str("name"), "hello");
  Eigen::MatrixXd m = r.MatrixD("m");
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(1, 2), 6);
}

TEST(Archive, DetectsCorruption) {
  std::string bytes = Sample().Bytes();
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  EXPECT_THROW(ArchiveReader(flipped, "demo", "mem"), Error);
  EXPECT_THROW(ArchiveReader(bytes.substr(0, bytes.size() - 3), "demo", "mem"), Error);
  EXPECT_THROW(ArchiveReader("garbage", "demo", "mem"), Error);
  EXPECT_THROW(ArchiveReader(bytes, "other", "mem"), Error);
  std::string wrong_version = bytes;
  wrong_version[8] = 99;
  EXPECT_THROW(ArchiveReader(wrong_version, "demo", "mem"), Error);
}

TEST(Archive, WrongFieldIsAnError) {
  std::string bytes = Sample().Bytes();
  ArchiveReader r(bytes, "demo", "mem");
  EXPECT_THROW(r.F64("x"), Error);  // the first field is "n"
}

}  // namespace
}  // namespace grasptune
