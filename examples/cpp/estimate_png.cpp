// Estimates PNG files of any size with the inference library alone, as
// `grasptune estimate` does: a model trained with image normalisation (preset
// best) finds the hand in each image and reports its box. Usage:
// estimate_png MODEL IMAGE.png...
#include <cstdio>
#include <string>
#include <vector>

#include <grasptune/model.h>

namespace gt = grasptune::api;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MODEL IMAGE.png...\n", argv[0]);
    return 2;
  }
  try {
    const gt::Model model = gt::Model::Load(argv[1]);
    std::printf("model: %dx%d images, classes", model.image_width(), model.image_height());
    for (const std::string& c : model.classes()) std::printf(" %s", c.c_str());
    std::printf(", views");
    for (double v : model.views()) std::printf(" %g", v);
    std::printf("\n");
    const std::vector<std::string> paths(argv + 2, argv + argc);
    for (const std::string& path : paths) {
      const gt::GrayFrame frame = gt::ReadPng(path);
      std::printf("%s: %dx%d pixels\n", path.c_str(), frame.width, frame.height);
    }
    gt::EstimateSettings settings;
    settings.mixture = true;
    const gt::EstimateResult e = model.EstimatePngs(paths, settings);
    for (int i = 0; i < e.size; ++i) {
      std::printf("estimate %d: %s view %g, %s %.4f (sd %.4f), %d kernels", i, e.grasp_class[i].c_str(),
                  e.view_azimuth_deg[i], gt::JointNames()[0].c_str(), e.angles[i * gt::kNumAngles],
                  e.angle_sd[i * gt::kNumAngles], e.mixture_kernels);
      if (!e.frame_box.empty())
        std::printf(", hand at x %d y %d, %dx%d", e.frame_box[i * 4], e.frame_box[i * 4 + 1], e.frame_box[i * 4 + 2],
                    e.frame_box[i * 4 + 3]);
      std::printf("\n");
    }
  } catch (const gt::Error& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}
