#include "util/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>

#include "util/atomic_file.h"
#include "util/error.h"

namespace grasptune {
namespace fs = std::filesystem;

void RgbImage::Paste(const GrayImage& g, int x0, int y0) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      int X = x0 + x, Y = y0 + y;
      if (X < 0 || Y < 0 || X >= width || Y >= height) continue;
      uint8_t v = g.at(x, y);
      uint8_t* p = at(X, Y);
      p[0] = p[1] = p[2] = v;
    }
}

void RgbImage::Paste(const RgbImage& g, int x0, int y0) {
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      int X = x0 + x, Y = y0 + y;
      if (X < 0 || Y < 0 || X >= width || Y >= height) continue;
      std::memcpy(at(X, Y), &g.pixels[(size_t(y) * g.width + x) * 3], 3);
    }
}

namespace {
void WritePngRaw(const fs::path& path, int w, int h, png_uint_32 format, const uint8_t* data) {
  if (w <= 0 || h <= 0) Fail("cannot write PNG '{}': empty image {}x{}", path.string(), w, h);
  CheckWritable(path, "PNG file");
  AtomicFile file(path);
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = format;
  if (!png_image_write_to_file(&img, file.temp_path().c_str(), 0, data, 0, nullptr))
    Fail("cannot write PNG '{}': {}", path.string(), img.message);
  file.Commit();
}
}  // namespace

void WritePng(const fs::path& path, const GrayImage& image) {
  WritePngRaw(path, image.width, image.height, PNG_FORMAT_GRAY, image.pixels.data());
}
void WritePng(const fs::path& path, const RgbImage& image) {
  WritePngRaw(path, image.width, image.height, PNG_FORMAT_RGB, image.pixels.data());
}

namespace {

constexpr png_uint_32 kMaxPngSide = 16384;

struct PngSource {
  const std::string* bytes;
  size_t pos = 0;
};

struct PngFailure {
  char message[256] = {0};
};

extern "C" void PngError(png_structp png, png_const_charp message) {
  auto* failure = static_cast<PngFailure*>(png_get_error_ptr(png));
  std::snprintf(failure->message, sizeof failure->message, "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}
extern "C" void PngWarning(png_structp, png_const_charp) {}

extern "C" void PngRead(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->bytes->size() - src->pos) png_error(png, "the file ends inside the image");
  std::memcpy(out, src->bytes->data() + src->pos, n);
  src->pos += n;
}

// Decodes to 8-bit RGBA. libpng reports errors by longjmp back here, so no
// object with a destructor lives in this frame: the caller owns every buffer.
// Returns false with the reason in `failure`.
bool DecodeRgba(const std::string& bytes, std::vector<uint8_t>* rgba, std::vector<png_bytep>* rows,
                png_uint_32* width, png_uint_32* height, PngFailure* failure) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0) {
    std::snprintf(failure->message, sizeof failure->message, "no PNG signature");
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, failure, PngError, PngWarning);
  if (!png) {
    std::snprintf(failure->message, sizeof failure->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  PngSource source{&bytes, 0};
  if (!info || setjmp(png_jmpbuf(png))) {
    if (!info) std::snprintf(failure->message, sizeof failure->message, "out of memory");
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  png_set_read_fn(png, &source, PngRead);
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);
  png_read_info(png, info);
  *width = png_get_image_width(png, info);
  *height = png_get_image_height(png, info);
  const int color = png_get_color_type(png, info);
  const bool alpha = (color & PNG_COLOR_MASK_ALPHA) != 0 || png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  png_set_expand(png);  // palette -> RGB, gray below 8 bits -> 8 bits, tRNS -> alpha
  if (png_get_bit_depth(png, info) == 16) png_set_scale_16(png);
  if ((color & PNG_COLOR_MASK_COLOR) == 0) png_set_gray_to_rgb(png);
  if (!alpha) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != size_t(*width) * 4) png_error(png, "unexpected row layout after conversion");
  rgba->resize(size_t(*width) * *height * 4);
  rows->resize(*height);
  for (png_uint_32 y = 0; y < *height; ++y) (*rows)[y] = rgba->data() + size_t(y) * *width * 4;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// 1-D area weights of resampling n_in samples onto n_out: output i covers
// [i, i + 1) * n_in / n_out of the input.
struct Span {
  int first = 0;
  std::vector<double> weights;  // per input sample from `first`, summing to 1
};
std::vector<Span> AreaWeights(int n_in, int n_out) {
  std::vector<Span> spans(static_cast<size_t>(n_out));
  const double step = double(n_in) / n_out;
  for (int i = 0; i < n_out; ++i) {
    const double lo = i * step, hi = (i + 1) * step;
    Span& s = spans[size_t(i)];
    s.first = std::min(n_in - 1, int(std::floor(lo)));
    for (int j = s.first; j < n_in && j < hi; ++j) {
      const double overlap = std::min(hi, double(j + 1)) - std::max(lo, double(j));
      if (overlap > 0) s.weights.push_back(overlap / step);
      else if (s.weights.empty()) ++s.first;
    }
  }
  return spans;
}

}  // namespace

GrayImage ReadPngGray(const fs::path& path) {
  const std::string bytes = ReadFile(path, "image");
  std::vector<uint8_t> rgba;
  std::vector<png_bytep> rows;
  png_uint_32 w = 0, h = 0;
  PngFailure failure;
  if (!DecodeRgba(bytes, &rgba, &rows, &w, &h, &failure))
    Fail("image '{}' is not a readable PNG: {}", path.string(), failure.message);
  if (w == 0 || h == 0) Fail("image '{}' is empty ({}x{})", path.string(), w, h);
  GrayImage out(static_cast<int>(w), static_cast<int>(h));
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    const uint8_t* p = &rgba[4 * i];
    const unsigned gray = (77u * p[0] + 150u * p[1] + 29u * p[2] + 128u) >> 8;
    out.pixels[i] = uint8_t((gray * p[3] + 127u) / 255u);
  }
  return out;
}

GrayImage FitImage(const GrayImage& image, int width, int height, uint8_t background) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * image.height)
    Fail("cannot fit an empty image");
  if (width <= 0 || height <= 0) Fail("cannot fit an image into {}x{}", width, height);
  if (image.width == width && image.height == height) return image;
  const double s = std::min(double(width) / image.width, double(height) / image.height);
  const int cw = std::clamp(int(std::lround(image.width * s)), 1, width);
  const int ch = std::clamp(int(std::lround(image.height * s)), 1, height);
  const int ox = (width - cw) / 2, oy = (height - ch) / 2;
  const std::vector<Span> xs = AreaWeights(image.width, cw), ys = AreaWeights(image.height, ch);
  // Horizontal pass (every input row onto cw columns), then vertical.
  std::vector<double> across(size_t(image.height) * cw);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < cw; ++x) {
      const Span& sp = xs[size_t(x)];
      double v = 0;
      for (size_t k = 0; k < sp.weights.size(); ++k) v += sp.weights[k] * image.at(sp.first + int(k), y);
      across[size_t(y) * cw + x] = v;
    }
  GrayImage out(width, height, background);
  for (int y = 0; y < ch; ++y) {
    const Span& sp = ys[size_t(y)];
    for (int x = 0; x < cw; ++x) {
      double v = 0;
      for (size_t k = 0; k < sp.weights.size(); ++k) v += sp.weights[k] * across[size_t(sp.first + int(k)) * cw + x];
      out.at(ox + x, oy + y) = uint8_t(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}

}  // namespace grasptune
