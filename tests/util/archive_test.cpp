#include "util/archive.h"

#include <gtest/gtest.h>

#include <limits>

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

// A complete archive around a hand-made payload (header and checksum right),
// so only the crafted field can be at fault.
std::string WrapPayload(const std::string& kind, const std::string& payload) {
  std::string out("GRASPTN\0", 8);
  auto put = [&out](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const uint32_t version = kArchiveVersion, klen = uint32_t(kind.size());
  const uint64_t size = payload.size(), sum = Fnv1a64(payload.data(), payload.size());
  put(&version, 4);
  put(&klen, 4);
  out += kind;
  put(&size, 8);
  out += payload;
  put(&sum, 8);
  return out;
}

std::string MatrixHeader(const std::string& key, int64_t rows, int64_t cols) {
  std::string p;
  const uint32_t n = uint32_t(key.size());
  p.append(reinterpret_cast<const char*>(&n), 4);
  p += key;
  p.append(reinterpret_cast<const char*>(&rows), 8);
  p.append(reinterpret_cast<const char*>(&cols), 8);
  return p;
}

TEST(Archive, CraftedMatrixShapesAreErrors) {
  // rows * cols * sizeof wraps to 0 in 64 bits: must not pass the size check.
  const std::pair<int64_t, int64_t> shapes[] = {
      {int64_t(1) << 32, int64_t(1) << 32}, {int64_t(1) << 62, 4}, {4, int64_t(1) << 61},
      {-1, 1}, {1, -5}, {std::numeric_limits<int64_t>::max(), 2}, {5, 1}};
  for (auto [r, c] : shapes) {
    const std::string bytes = WrapPayload("demo", MatrixHeader("m", r, c) + std::string(16, '\0'));
    ArchiveReader in(bytes, "demo", "mem");
    EXPECT_THROW(in.MatrixD("m"), Error) << r << "x" << c;
    ArchiveReader inf(bytes, "demo", "mem");
    EXPECT_THROW(inf.MatrixF("m"), Error) << r << "x" << c;
  }
  // What fits is read.
  const std::string ok = WrapPayload("demo", MatrixHeader("m", 2, 1) + std::string(16, '\0'));
  ArchiveReader in(ok, "demo", "mem");
  EXPECT_EQ(in.MatrixD("m").rows(), 2);
  const std::string empty = WrapPayload("demo", MatrixHeader("m", int64_t(1) << 40, 0));
  ArchiveReader e(empty, "demo", "mem");
  EXPECT_EQ(e.MatrixD("m").size(), 0);
}

TEST(Archive, IsLittleEndian) {
  // The documented byte order: the version field right after the magic.
  const std::string bytes = Sample().Bytes();
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]), kArchiveVersion & 0xff);
  EXPECT_EQ(bytes[11], 0);
}

}  // namespace
}  // namespace grasptune
