#include "hand/gltf_accessor.h"

#include <tiny_gltf.h>

#include <cstring>

#include "util/error.h"

namespace grasptune {
namespace {

double ReadComponent(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: return 0;  // rejected by the caller before reaching here
  }
}

}  // namespace

std::vector<double> ReadAccessor(const tinygltf::Model& model, int index, int components,
                                 const std::string& what, const std::string& file) {
  if (index < 0 || index >= int(model.accessors.size()))
    Fail("hand model {}: {} refers to missing accessor {}", file, what, index);
  const tinygltf::Accessor& acc = model.accessors[index];
  if (acc.sparse.isSparse) Fail("hand model {}: {} uses a sparse accessor (not supported)", file, what);
  const int ncomp = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
  const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
  if (ncomp != components || csize <= 0 || acc.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
    Fail("hand model {}: {} has {} components of type {}, expected {}", file, what, ncomp,
         acc.componentType, components);
  if (acc.bufferView < 0 || acc.bufferView >= int(model.bufferViews.size()))
    Fail("hand model {}: {} has no buffer view", file, what);
  const tinygltf::BufferView& view = model.bufferViews[acc.bufferView];
  if (view.buffer < 0 || view.buffer >= int(model.buffers.size()))
    Fail("hand model {}: {} refers to a missing buffer", file, what);
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const size_t elem = size_t(ncomp) * csize;
  const size_t stride = view.byteStride ? view.byteStride : elem;
  const size_t start = view.byteOffset + acc.byteOffset;
  if (acc.count > 0) {
    const size_t end = start + stride * (acc.count - 1) + elem;
    if (stride < elem || end > view.byteOffset + view.byteLength || end > data.size())
      Fail("hand model {}: {} runs past the end of its buffer (corrupt file?)", file, what);
  }
  std::vector<double> out(acc.count * size_t(ncomp));
  for (size_t i = 0; i < acc.count; ++i) {
    const unsigned char* p = data.data() + start + i * stride;
    for (int c = 0; c < ncomp; ++c)
      out[i * ncomp + c] = ReadComponent(p + size_t(c) * csize, acc.componentType, acc.normalized);
  }
  return out;
}

}  // namespace grasptune
