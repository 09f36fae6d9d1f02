#pragma once
// SHA-256 (FIPS 180-4), for keys that must change whenever a file's content
// does (the hand mesh a cached data set was generated with).
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace grasptune {

class Sha256 {
 public:
  Sha256();
  void Update(const void* data, size_t n);
  std::array<uint8_t, 32> Finish();  // once; the object is spent after it

 private:
  void Block(const uint8_t* p);
  std::array<uint32_t, 8> h_;
  std::array<uint8_t, 64> buf_{};
  size_t used_ = 0;
  uint64_t bytes_ = 0;
};

// Lower-case hex of the digest of `bytes`.
std::string Sha256Hex(std::string_view bytes);
// Of a file's content, read in pieces; throws Error naming `what` and the
// file when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path, const std::string& what);

}  // namespace grasptune
