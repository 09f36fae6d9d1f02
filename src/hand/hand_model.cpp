// Loading a skinned glTF hand. Only what skinning needs is read: the skinned
// mesh, the skin's joints and inverse bind matrices, and the rest transforms
// of the joint nodes. Vertices are kept exactly as the file has them.
#include "hand/hand_model.h"

#include <tiny_gltf.h>

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>

#include "hand/gltf_accessor.h"
#include "hand/webxr_joints.h"
#include "util/error.h"

namespace grasptune {
namespace fs = std::filesystem;
namespace {

// Textures are irrelevant to a gray renderer; skipping their decoding keeps
// loading fast and independent of image codecs.
bool IgnoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model ReadGltf(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) Fail("hand model {}: file not found", file);
  char magic[4] = {0, 0, 0, 0};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) Fail("hand model {}: cannot open file", file);
    in.read(magic, 4);
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(IgnoreImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok;
  if (std::string(magic, 4) == "glTF") {
    ok = loader.LoadBinaryFromFile(&model, &err, &warn, file);
  } else if (magic[0] == '{' || path.extension() == ".gltf") {
    ok = loader.LoadASCIIFromFile(&model, &err, &warn, file);
  } else {
    Fail("hand model {}: not a glTF file (neither GLB magic nor JSON)", file);
  }
  if (!ok) Fail("hand model {}: not a valid glTF 2.0 file: {}", file, err.empty() ? warn : err);
  return model;
}

Eigen::Affine3d NodeLocal(const tinygltf::Node& n) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[c * 4 + r];  // glTF is column-major
    t.matrix() = m;
    return t;
  }
  if (n.translation.size() == 3) t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)  // glTF stores x, y, z, w
    t.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized());
  if (n.scale.size() == 3) t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return t;
}

// World transforms of all nodes through the node tree (armature space for a
// skin, since glTF ignores the skinned mesh node's own transform).
std::vector<Eigen::Affine3d> NodeWorld(const tinygltf::Model& m, const std::string& file) {
  const int n = int(m.nodes.size());
  std::vector<int> parent(n, -1);
  for (int i = 0; i < n; ++i)
    for (int c : m.nodes[i].children) {
      if (c < 0 || c >= n || parent[c] != -1) Fail("hand model {}: malformed node tree", file);
      parent[c] = i;
    }
  std::vector<Eigen::Affine3d> world(n);
  std::vector<int> state(n, 0);  // 0 new, 1 in progress, 2 done
  std::function<void(int)> visit = [&](int i) {
    if (state[i] == 2) return;
    if (state[i] == 1) Fail("hand model {}: node tree has a cycle", file);
    state[i] = 1;
    Eigen::Affine3d w = NodeLocal(m.nodes[i]);
    if (parent[i] >= 0) {
      visit(parent[i]);
      w = world[parent[i]] * w;
    }
    world[i] = w;
    state[i] = 2;
  };
  for (int i = 0; i < n; ++i) visit(i);
  return world;
}

}  // namespace

HandModel HandModel::Load(const fs::path& path) {
  const std::string file = path.string();
  tinygltf::Model m = ReadGltf(path);
  if (m.skins.empty()) Fail("hand model {}: no skin (the hand must be a skinned mesh)", file);

  int skin_index = -1, mesh_index = -1;
  for (const tinygltf::Node& n : m.nodes)
    if (n.skin >= 0 && n.mesh >= 0) {
      skin_index = n.skin;
      mesh_index = n.mesh;
      break;
    }
  if (skin_index < 0 || skin_index >= int(m.skins.size()) || mesh_index >= int(m.meshes.size()))
    Fail("hand model {}: no node carries both a mesh and a skin", file);
  const tinygltf::Skin& skin = m.skins[skin_index];
  const int nj = int(skin.joints.size());

  HandModel h;
  h.path_ = path;
  std::vector<Eigen::Affine3d> world = NodeWorld(m, file);
  for (int j = 0; j < nj; ++j) {
    const int node = skin.joints[j];
    if (node < 0 || node >= int(m.nodes.size())) Fail("hand model {}: skin joint {} is not a node", file, j);
    h.joint_names_.push_back(m.nodes[node].name);
    h.rest_global_.push_back(world[node].cast<float>());
  }
  std::string missing;
  for (const std::string& name : WebXrJointNames())
    if (h.JointIndex(name) < 0) missing += (missing.empty() ? "" : ", ") + name;
  if (!missing.empty()) Fail("hand model {}: skin lacks the WebXR hand joints: {}", file, missing);

  if (skin.inverseBindMatrices >= 0) {
    std::vector<double> ibm = ReadAccessor(m, skin.inverseBindMatrices, 16, "inverse bind matrices", file);
    if (int(ibm.size()) != 16 * nj) Fail("hand model {}: {} inverse bind matrices for {} joints", file, ibm.size() / 16, nj);
    for (int j = 0; j < nj; ++j) {
      Eigen::Affine3f a;
      a.matrix() = Eigen::Map<const Eigen::Matrix4d>(&ibm[16 * j]).cast<float>();
      h.inverse_bind_.push_back(a);
    }
  } else {
    h.inverse_bind_.assign(nj, Eigen::Affine3f::Identity());  // the glTF default
  }

  // Concatenate every triangle primitive of the skinned mesh.
  std::vector<float> pos, nrm;
  std::vector<int> tri, joints;
  std::vector<float> weights;
  bool have_normals = true;
  for (const tinygltf::Primitive& prim : m.meshes[mesh_index].primitives) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
    auto attr = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0 || attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0)
      Fail("hand model {}: skinned mesh primitive lacks POSITION, JOINTS_0 or WEIGHTS_0", file);
    const int base = int(pos.size() / 3);
    std::vector<double> p = ReadAccessor(m, attr("POSITION"), 3, "POSITION", file);
    const size_t nv = p.size() / 3;
    std::vector<double> jt = ReadAccessor(m, attr("JOINTS_0"), 4, "JOINTS_0", file);
    std::vector<double> wt = ReadAccessor(m, attr("WEIGHTS_0"), 4, "WEIGHTS_0", file);
    if (jt.size() != 4 * nv || wt.size() != 4 * nv)
      Fail("hand model {}: JOINTS_0/WEIGHTS_0 count differs from POSITION", file);
    std::vector<double> nn;
    if (attr("NORMAL") >= 0) {
      nn = ReadAccessor(m, attr("NORMAL"), 3, "NORMAL", file);
      if (nn.size() != 3 * nv) Fail("hand model {}: NORMAL count differs from POSITION", file);
    } else {
      have_normals = false;
    }
    for (size_t i = 0; i < 3 * nv; ++i) {
      pos.push_back(float(p[i]));
      nrm.push_back(nn.empty() ? 0.f : float(nn[i]));
    }
    for (size_t i = 0; i < nv; ++i) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        const double j = jt[4 * i + k], w = wt[4 * i + k];
        if (w != 0 && (j < 0 || j >= nj)) Fail("hand model {}: vertex {} uses joint {} of {}", file, base + i, j, nj);
        if (!(w >= 0)) Fail("hand model {}: vertex {} has a negative or NaN weight", file, base + i);
        sum += w;
      }
      if (!(sum > 0)) Fail("hand model {}: vertex {} has no skin weight", file, base + i);
      for (int k = 0; k < 4; ++k) {
        const double w = wt[4 * i + k];
        joints.push_back(w != 0 ? int(jt[4 * i + k]) : 0);
        weights.push_back(float(w / sum));  // exporters leave sums of 1 +- 1e-7
      }
    }
    std::vector<double> idx;
    if (prim.indices >= 0) {
      idx = ReadAccessor(m, prim.indices, 1, "indices", file);
    } else {
      for (size_t i = 0; i < nv; ++i) idx.push_back(double(i));
    }
    if (idx.size() % 3 != 0) Fail("hand model {}: index count {} is not a multiple of 3", file, idx.size());
    for (double v : idx) {
      if (v < 0 || v >= double(nv)) Fail("hand model {}: index {} out of range ({} vertices)", file, v, nv);
      tri.push_back(base + int(v));
    }
  }
  const int nv = int(pos.size() / 3);
  if (nv == 0 || tri.empty()) Fail("hand model {}: the skinned mesh has no triangles", file);
  h.bind_.positions = Eigen::Map<Eigen::Matrix3Xf>(pos.data(), 3, nv);
  h.bind_.normals = Eigen::Map<Eigen::Matrix3Xf>(nrm.data(), 3, nv);
  h.bind_.triangles = Eigen::Map<Eigen::Matrix3Xi>(tri.data(), 3, int(tri.size() / 3));
  if (have_normals) {
    h.bind_.normals.colwise().normalize();
  } else {
    ComputeVertexNormals(h.bind_);
  }
  h.skin_joints_ = Eigen::Map<Eigen::Matrix<int, 4, Eigen::Dynamic>>(joints.data(), 4, nv);
  h.skin_weights_ = Eigen::Map<Eigen::Matrix<float, 4, Eigen::Dynamic>>(weights.data(), 4, nv);
  h.FinishLoad();
  return h;
}

fs::path HandModel::DefaultPath() {
  if (const char* env = std::getenv("GRASPTUNE_HAND"); env && *env) {
    if (!fs::exists(env)) Fail("hand model {} (from $GRASPTUNE_HAND): file not found", env);
    return env;
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    tried.push_back(exe.parent_path().parent_path() / "data/hand/right.glb");
    tried.push_back(exe.parent_path().parent_path() / "share/grasptune/hand/right.glb");  // installed
  }
  // The file holding this code when it is not the executable (the Python
  // module in build/python, an installed shared library): the build tree's
  // source folder, or the install prefix's share/grasptune.
  Dl_info self{};
  if (dladdr(reinterpret_cast<const void*>(&HandModel::DefaultPath), &self) != 0 && self.dli_fname) {
    const fs::path dir = fs::absolute(fs::path(self.dli_fname), ec).parent_path();
    if (!ec && dir != exe.parent_path()) {
      tried.push_back(dir.parent_path().parent_path() / "data/hand/right.glb");
      tried.push_back(dir.parent_path() / "share/grasptune/hand/right.glb");
      tried.push_back(dir.parent_path().parent_path().parent_path() / "share/grasptune/hand/right.glb");
    }
  }
  // This source file's absolute path (CMake compiles with absolute paths)
  // finds the source tree's data folder for binaries run from anywhere.
  tried.push_back(fs::path(__FILE__).parent_path().parent_path().parent_path() / "data/hand/right.glb");
  for (const fs::path& p : tried)
    if (fs::is_regular_file(p, ec)) return p.lexically_normal();
  std::string list;
  for (const fs::path& p : tried) {
    list += ' ';
    list += p.lexically_normal().string();
  }
  Fail("no hand model found: set $GRASPTUNE_HAND or run scripts/setup (looked for{})", list);
}

int HandModel::JointIndex(const std::string& name) const {
  for (size_t i = 0; i < joint_names_.size(); ++i)
    if (joint_names_[i] == name) return int(i);
  return -1;
}

}  // namespace grasptune
