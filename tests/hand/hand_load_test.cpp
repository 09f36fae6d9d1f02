// Bad inputs must give an Error that names the file and what is wrong.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <random>
#include <fstream>
#include <string>
#include <vector>

#include "hand/hand_model.h"
#include "util/error.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {
namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) {
  return test_support::TestTempDir() / name;
}

void WriteBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string Base64(const std::string& s) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < s.size(); i += 3) {
    uint32_t v = uint8_t(s[i]) << 16;
    if (i + 1 < s.size()) v |= uint8_t(s[i + 1]) << 8;
    if (i + 2 < s.size()) v |= uint8_t(s[i + 2]);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < s.size() ? t[(v >> 6) & 63] : '=';
    out += i + 2 < s.size() ? t[v & 63] : '=';
  }
  return out;
}

template <typename T>
void Append(std::string& buf, const std::vector<T>& v) {
  buf.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A valid skinned one-triangle glTF whose single joint is named `joint`.
// With skin=false the mesh has no skin at all.
std::string TinyGltf(const std::string& joint, bool skin) {
  std::string buf;
  Append(buf, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});              // 36 bytes positions
  Append(buf, std::vector<uint8_t>(12, 0));                                // 12 bytes joints
  Append(buf, std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});     // 48 bytes weights
  Append(buf, std::vector<uint16_t>{0, 1, 2, 0});                          // 8 bytes indices (padded)
  Append(buf, std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});  // 64 bytes IBM
  const std::string attrs = skin ? R"("POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2)" : R"("POSITION":0)";
  std::string j = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],)";
  j += skin ? R"("nodes":[{"mesh":0,"skin":0},{"name":")" + joint + R"("}],)" : R"("nodes":[{"mesh":0},{"name":"x"}],)";
  if (skin) j += R"("skins":[{"joints":[1],"inverseBindMatrices":4}],)";
  j += R"("meshes":[{"primitives":[{"attributes":{)" + attrs + R"(},"indices":3}]}],)";
  j += R"("accessors":[)"
       R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
       R"({"bufferView":1,"componentType":5121,"count":3,"type":"VEC4"},)"
       R"({"bufferView":2,"componentType":5126,"count":3,"type":"VEC4"},)"
       R"({"bufferView":3,"componentType":5123,"count":3,"type":"SCALAR"},)"
       R"({"bufferView":4,"componentType":5126,"count":1,"type":"MAT4"}],)";
  j += R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12},)"
       R"({"buffer":0,"byteOffset":48,"byteLength":48},{"buffer":0,"byteOffset":96,"byteLength":6},)"
       R"({"buffer":0,"byteOffset":104,"byteLength":64}],)";
  j += R"("buffers":[{"byteLength":168,"uri":"data:application/octet-stream;base64,)" + Base64(buf) + R"("}]})";
  return j;
}

// Runs Load and returns the error message ("" if it loaded).
std::string LoadError(const fs::path& p) {
  try {
    HandModel::Load(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(HandLoad, MissingFileNamesTheFile) {
  const std::string msg = LoadError("/nonexistent/dir/hand.glb");
  EXPECT_NE(msg.find("/nonexistent/dir/hand.glb"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(HandLoad, RandomBytesAreNotGltf) {
  const fs::path p = TempPath("noise.glb");
  const char noise[] = "\x01\x02garbage that is not a model\xff";
  WriteBytes(p, std::string(noise, sizeof noise - 1));
  const std::string msg = LoadError(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a"), std::string::npos) << msg;
}

TEST(HandLoad, TruncatedGlbIsRejected) {
  const std::string bytes = ReadBytes(HandModel::DefaultPath());
  ASSERT_GT(bytes.size(), 4000u);
  for (size_t len : {size_t(12), size_t(300), bytes.size() / 2, bytes.size() - 7}) {
    const fs::path p = TempPath("truncated.glb");
    WriteBytes(p, bytes.substr(0, len));
    const std::string msg = LoadError(p);
    EXPECT_NE(msg.find(p.string()), std::string::npos) << "length " << len << ": " << msg;
  }
}

TEST(HandLoad, CorruptedGlbNeverCrashes) {
  // Flip bytes all over the file: each variant must load or fail cleanly.
  const std::string bytes = ReadBytes(HandModel::DefaultPath());
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::string b = bytes;
    for (int k = 0; k < 20; ++k) b[rng() % b.size()] = char(rng());
    const fs::path p = TempPath("corrupt.glb");
    WriteBytes(p, b);
    try {
      HandModel h = HandModel::Load(p);
      EXPECT_GT(h.bind_mesh().num_vertices(), 0);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
  }
}

TEST(HandLoad, GltfWithoutWebXrJointsListsWhatIsMissing) {
  const fs::path p = TempPath("bone.gltf");
  WriteBytes(p, TinyGltf("bone", true));
  const std::string msg = LoadError(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("WebXR"), std::string::npos) << msg;
  EXPECT_NE(msg.find("index-finger-phalanx-distal"), std::string::npos) << msg;
}

TEST(HandLoad, GltfWithoutSkinIsRejected) {
  const fs::path p = TempPath("noskin.gltf");
  WriteBytes(p, TinyGltf("", false));
  const std::string msg = LoadError(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("no skin"), std::string::npos) << msg;
}

TEST(HandLoad, DefaultHandLoadsFromGlb) {
  const HandModel h = HandModel::LoadDefault();
  EXPECT_EQ(h.path(), HandModel::DefaultPath());
}

}  // namespace
}  // namespace grasptune
