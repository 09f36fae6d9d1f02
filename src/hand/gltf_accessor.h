#pragma once
// Bounds-checked reading of glTF accessors (internal to the hand module).
// Every failure is a user error naming the file, since a corrupt or hostile
// file must never crash the loader.
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace grasptune {

// Reads accessor `index` of `model` as a flat array of doubles, `components`
// per element (SCALAR 1, VEC3 3, VEC4 4, MAT4 16). Normalised integer
// components are mapped to [0, 1] when `normalized` is set on the accessor
// (glTF WEIGHTS_0 stored as u8/u16). `what` and `file` name the data in errors.
std::vector<double> ReadAccessor(const tinygltf::Model& model, int index, int components,
                                 const std::string& what, const std::string& file);

}  // namespace grasptune
