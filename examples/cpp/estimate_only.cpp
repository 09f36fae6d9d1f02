// Loads a model and estimates raw 8-bit images with the inference library
// alone. Usage: estimate_only MODEL IMAGES.raw
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include <grasptune/model.h>

namespace gt = grasptune::api;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MODEL IMAGES.raw\n", argv[0]);
    return 2;
  }
  try {
    const gt::Model model = gt::Model::Load(argv[1]);
    std::ifstream in(argv[2], std::ios::binary);
    const std::vector<unsigned char> pixels((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t per_image = std::size_t(model.image_width()) * model.image_height();
    if (pixels.empty() || pixels.size() % per_image != 0) {
      std::fprintf(stderr, "error: %s does not hold whole %dx%d images\n", argv[2], model.image_width(),
                   model.image_height());
      return 1;
    }
    const gt::EstimateResult e = model.Estimate(pixels.data(), pixels.size() / per_image);
    for (int i = 0; i < e.size; ++i)
      std::printf("frame %d: %s view %g, %s %.4f (sd %.4f)\n", i, e.grasp_class[i].c_str(), e.view_azimuth_deg[i],
                  gt::JointNames()[0].c_str(), e.angles[i * gt::kNumAngles], e.angle_sd[i * gt::kNumAngles]);
  } catch (const gt::Error& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}
