#pragma once
// grasptune's inference API: load a trained model and estimate the 16 joint
// angles, grasp class and viewpoint of gray images. Needs only the library
// grasptune::inference (no HDF5, glTF or renderer). Stable: nothing here
// exposes grasptune's internals or third-party types.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasptune::api {

// Every failure: bad input, unreadable or corrupt files. what() is the
// command line's message, naming the input at fault.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const char* Version();
inline constexpr int kNumAngles = 16;
std::vector<std::string> JointNames();  // the 16 angles, in the order of every result

// An 8-bit gray image, row-major.
struct GrayFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // height x width
};
// Any PNG (bit depth 1-16; gray, RGB, palette, with or without alpha) as
// 8-bit gray, as `grasptune estimate` reads it; with fit_width and
// fit_height > 0, fitted into that size keeping its aspect ratio (area
// averaging, black margins) as estimate fits a PNG for a model without
// normalisation. Error naming the file when it cannot be read.
GrayFrame ReadPng(const std::string& path, int fit_width = 0, int fit_height = 0);

struct EstimateSettings {
  double soft_temperature = 0;  // > 0: softmax(-err / T) combination of every module
  int threads = 0;              // 0: all cores
  bool mixture = false;         // also the selected module's whole mixture (EstimateResult::mixture_*)
};

struct EstimateResult {
  int size = 0, modules = 0;
  std::vector<float> angles;      // size x 16, degrees, row-major
  std::vector<float> angle_sd;    // size x 16: SD of the selected module's most probable kernel
  std::vector<float> mixture_sd;  // size x 16: SD of the selected module's whole mixture
  std::vector<float> errors;      // size x modules: squared feature error of every module
  std::vector<int> module;        // size: index of the selected module
  std::vector<std::string> grasp_class;  // size: its class
  std::vector<double> view_azimuth_deg, view_elevation_deg;  // size: its view
  // With EstimateSettings::mixture: the selected module's kernels, padded to
  // mixture_kernels per image with zero priors (a smaller module has fewer).
  int mixture_kernels = 0;
  std::vector<float> mixture_priors;  // size x mixture_kernels
  std::vector<float> mixture_means;   // size x mixture_kernels x 16, degrees
  std::vector<float> mixture_sds;     // size x mixture_kernels x 16, degrees
  // Where the model normalises its frames: size x 4, the hand's box (x, y,
  // width, height) in each image as given; empty otherwise.
  std::vector<int> frame_box;
};

// A trained module bank (the command line's model file).
class Model {
 public:
  static Model Load(const std::string& path);
  void Save(const std::string& path) const;  // atomic
  int image_width() const;
  int image_height() const;
  std::vector<std::string> module_labels() const;  // "PG@-20", ...
  std::vector<std::string> classes() const;        // grasp classes of its modules, in module order
  std::vector<double> views() const;               // module azimuths (degrees), ascending
  // What `grasptune info --json` prints.
  std::string DescribeJson() const;
  // n 8-bit gray images of image_width() x image_height(), row-major, one after another.
  // A model trained with image normalisation (preset best) first brings each
  // to its canonical framing and intensity, as training did; an image with no
  // hand region (or two) is an Error naming its index.
  EstimateResult Estimate(const std::uint8_t* images, std::size_t n, const EstimateSettings& settings = {}) const;
  // PNG files of any size and format, read as `grasptune estimate` reads them:
  // a model with normalisation finds the hand in each (frame_box); another
  // fits it to its size keeping the aspect ratio. Errors name the file.
  EstimateResult EstimatePngs(const std::vector<std::string>& paths, const EstimateSettings& settings = {}) const;

  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;
  ~Model();
  struct Impl;
  explicit Model(std::unique_ptr<Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace grasptune::api
