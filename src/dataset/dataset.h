#pragma once
// A data set of rendered grasping-action frames with exact joint angles, and
// its HDF5 file (readable by h5py and MATLAB without grasptune):
//   images uint8 [N,H,W]; joints float32 [N,16] (degrees); grasp_class int32 [N];
//   view_azimuth_deg, view_elevation_deg float32 [N]; action int32 [N] (index
//   within its class); frame int32 [N]. Root attributes: joint_names,
//   class_names, generator_options (JSON), seed, grasptune_version.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hand/angles.h"

namespace grasptune {

struct Dataset {
  int width = 0, height = 0;
  std::vector<uint8_t> images;  // N * height * width
  std::vector<float> joints;    // N * 16
  std::vector<int32_t> grasp_class, action, frame;
  std::vector<float> view_azimuth_deg, view_elevation_deg;
  std::vector<std::string> class_names, joint_names;
  std::string generator_options_json = "{}";
  uint64_t seed = 0;
  std::string version;

  size_t size() const { return grasp_class.size(); }
  size_t pixels_per_image() const { return size_t(width) * height; }
  const uint8_t* image(size_t i) const { return images.data() + i * pixels_per_image(); }
  JointAngles angles(size_t i) const;
  void Reserve(size_t n);
  // Throws Error if the arrays disagree in length (names `source`).
  void Validate(const std::string& source) const;
};

// Atomic: written to a temporary name, renamed when complete.
void WriteDataset(const std::filesystem::path& path, const Dataset& data);
// Throws Error naming the file and the missing or malformed dataset.
Dataset ReadDataset(const std::filesystem::path& path);

}  // namespace grasptune
