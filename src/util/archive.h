#pragma once
// A small versioned binary container for model files.
//
// Layout: 8-byte magic "GRASPTN\0", u32 format version, u32 kind length, kind
// string (e.g. "mdn", "system"), u64 payload size, payload, u64 FNV-1a checksum
// of the payload. Inside the payload every value is preceded by its key, so a
// reader that asks for the wrong field, or a file written by another layout,
// fails with a clear message instead of reading garbage.
//
// Byte order: little-endian throughout (integers, IEEE doubles and floats,
// matrices column-major). Values are written as their in-memory bytes, so
// archive.cpp refuses to compile on a big-endian host. Every stored size is
// checked against the bytes that remain before anything is allocated.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grasptune {

inline constexpr uint32_t kArchiveVersion = 1;

class ArchiveWriter {
 public:
  explicit ArchiveWriter(std::string kind) : kind_(std::move(kind)) {}
  void U64(const std::string& key, uint64_t v);
  void I64(const std::string& key, int64_t v);
  void F64(const std::string& key, double v);
  void Str(const std::string& key, const std::string& v);
  void MatrixD(const std::string& key, const Eigen::MatrixXd& m);
  void MatrixF(const std::string& key, const Eigen::MatrixXf& m);
  void VectorD(const std::string& key, const Eigen::VectorXd& v) { MatrixD(key, v); }
  // Nested archive (e.g. one network inside a system file).
  void Child(const std::string& key, const ArchiveWriter& child);

  std::string Bytes() const;  // complete file contents
  void Save(const std::filesystem::path& path) const;  // atomic write

 private:
  void Key(const std::string& key);
  void Raw(const void* p, size_t n) { payload_.append(static_cast<const char*>(p), n); }
  std::string kind_, payload_;
};

class ArchiveReader {
 public:
  // `source` names the input in error messages (usually the file path).
  ArchiveReader(const std::string& bytes, const std::string& expected_kind, std::string source);
  static ArchiveReader Load(const std::filesystem::path& path, const std::string& expected_kind);

  uint64_t U64(const std::string& key);
  int64_t I64(const std::string& key);
  double F64(const std::string& key);
  std::string Str(const std::string& key);
  Eigen::MatrixXd MatrixD(const std::string& key);
  Eigen::MatrixXf MatrixF(const std::string& key);
  Eigen::VectorXd VectorD(const std::string& key);
  ArchiveReader Child(const std::string& key, const std::string& expected_kind);
  const std::string& kind() const { return kind_; }
  const std::string& source() const { return source_; }

 private:
  ArchiveReader() = default;
  void Key(const std::string& key);
  void Raw(void* p, size_t n);
  std::string kind_, payload_, source_;
  size_t pos_ = 0;
};

uint64_t Fnv1a64(const void* data, size_t n);

}  // namespace grasptune
