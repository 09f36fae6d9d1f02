#include "dataset/dataset.h"

#include <cmath>

#include "util/error.h"

namespace grasptune {

JointAngles Dataset::angles(size_t i) const {
  GT_CHECK(i < size());
  JointAngles a;
  for (int k = 0; k < kNumAngles; ++k) a[k] = joints[i * kNumAngles + k];
  return a;
}

void Dataset::Reserve(size_t n) {
  images.reserve(n * pixels_per_image());
  joints.reserve(n * kNumAngles);
  grasp_class.reserve(n);
  action.reserve(n);
  frame.reserve(n);
  view_azimuth_deg.reserve(n);
  view_elevation_deg.reserve(n);
}

void Dataset::Validate(const std::string& source) const {
  const size_t n = size();
  auto check_length = [&](const char* name, size_t have, size_t want) {
    if (have != want)
      Fail("data set '{}': '{}' has {} values, expected {} for {} frames", source, name, have,
           want, n);
  };
  if (width <= 0 || height <= 0)
    Fail("data set '{}': image size {}x{} is not positive", source, width, height);
  check_length("images", images.size(), n * pixels_per_image());
  check_length("joints", joints.size(), n * kNumAngles);
  check_length("action", action.size(), n);
  check_length("frame", frame.size(), n);
  check_length("view_azimuth_deg", view_azimuth_deg.size(), n);
  check_length("view_elevation_deg", view_elevation_deg.size(), n);
  if (joint_names.size() != size_t(kNumAngles))
    Fail("data set '{}': {} joint names, expected {}", source, joint_names.size(), kNumAngles);
  for (size_t i = 0; i < n; ++i) {
    if (grasp_class[i] < 0 || size_t(grasp_class[i]) >= class_names.size())
      Fail("data set '{}': frame {} has grasp_class {}, but there are {} class names", source, i,
           grasp_class[i], class_names.size());
    if (action[i] < 0 || frame[i] < 0)
      Fail("data set '{}': frame {} has a negative action or frame index", source, i);
  }
  for (size_t i = 0; i < joints.size(); ++i)
    if (!std::isfinite(joints[i]))
      Fail("data set '{}': joint angle {} of frame {} is not finite", source, i % kNumAngles,
           i / kNumAngles);
}

}  // namespace grasptune
