#pragma once
// Histograms of oriented gradients (Dalal & Triggs 2005, "Histograms of
// Oriented Gradients for Human Detection", CVPR): centred [-1 0 1] gradients,
// unsigned orientation (0-180 deg) voted into `bins` bins by magnitude with
// linear interpolation between the two nearest bins, cells of cell x cell
// pixels, blocks of block x block cells at a stride of one cell, each block
// normalised by L2-Hys (L2, clip at 0.2, L2 again). Pixels past the last whole
// cell (the image's right and bottom margins) are not used. Simplification
// against the paper: no spatial (bilinear) vote between neighbouring cells
// and no Gaussian block window.
#include <string>

namespace grasptune {

struct HogOptions {
  int bins = 9;
  int cell = 8;   // pixels
  int block = 2;  // cells
  bool IsValid(int height, int width, std::string* error) const;
};

class HogDescriptor {
 public:
  // Throws Error unless the options fit an image of height x width pixels.
  HogDescriptor(int height, int width, HogOptions options = {});
  int height() const { return height_; }
  int width() const { return width_; }
  const HogOptions& options() const { return options_; }
  int cells_y() const { return height_ / options_.cell; }
  int cells_x() const { return width_ / options_.cell; }
  int dim() const;  // blocks * block^2 * bins
  // image: height*width row-major pixels; out: dim() values.
  void Compute(const float* image, float* out) const;

 private:
  int height_, width_;
  HogOptions options_;
};

}  // namespace grasptune
