#include "util/sha256.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

// FIPS 180-4's examples (and the empty message), as sha256sum gives them.
TEST(Sha256, KnownDigests) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PiecesGiveTheWholesDigest) {
  std::string s;
  for (int i = 0; i < 1000; ++i) s += char(i * 7);
  Sha256 h;
  for (size_t at = 0; at < s.size(); at += 63) h.Update(s.data() + at, std::min<size_t>(63, s.size() - at));
  const auto d = h.Finish();
  std::string hex;
  for (uint8_t b : d) hex += fmt::format("{:02x}", b);
  EXPECT_EQ(hex, Sha256Hex(s));
}

TEST(Sha256, OfAFileAndOfAMissingOne) {
  const auto path = test_support::TestTempDir() / "abc.bin";
  std::ofstream(path, std::ios::binary) << "abc";
  EXPECT_EQ(Sha256OfFile(path, "hand model"), Sha256Hex("abc"));
  std::filesystem::remove(path);
  EXPECT_THROW(Sha256OfFile(path, "hand model"), Error);
}

}  // namespace
}  // namespace grasptune
