// The inference API (include/grasptune/model.h) over ModuleBank.
#include <algorithm>

#include "api/api_impl.h"
#include "bank/bank_description.h"
#include "util/image.h"
#include "pose/angles.h"
#include "util/json_text.h"
#include "util/version.h"

namespace grasptune::api {

const char* Version() { return kVersion; }

std::vector<std::string> JointNames() {
  std::vector<std::string> names;
  for (auto n : AngleNames()) names.emplace_back(n);
  return names;
}

namespace {

ModelEstimateRequest RequestOf(const EstimateSettings& settings) {
  ModelEstimateRequest r;
  if (settings.soft_temperature != 0) r.soft = settings.soft_temperature;
  r.threads = settings.threads;
  r.mixture = settings.mixture;
  return r;
}

EstimateResult ToResult(const TrainedModel& model, const ModelFrames& frames, const ModelEstimate& got) {
  const ModuleBank& bank = model.bank;
  const Estimates& e = got.estimates;
  const EstimateUncertainty& u = got.uncertainty;
  EstimateResult r;
  r.size = e.size();
  r.modules = bank.num_modules();
  r.angles.assign(e.angles.data(), e.angles.data() + e.angles.size());
  r.angle_sd.assign(u.kernel_sd.data(), u.kernel_sd.data() + u.kernel_sd.size());
  r.mixture_sd.assign(u.mixture_sd.data(), u.mixture_sd.data() + u.mixture_sd.size());
  r.errors.assign(e.errors.data(), e.errors.data() + e.errors.size());
  r.module = e.selected;
  for (int s : e.selected) {
    const ModuleKey& k = bank.modules()[s].key;
    r.grasp_class.push_back(k.grasp_class);
    r.view_azimuth_deg.push_back(k.azimuth_deg);
    r.view_elevation_deg.push_back(k.elevation_deg);
  }
  for (const auto& f : frames.framing)
    if (f) r.frame_box.insert(r.frame_box.end(), {f->box_x, f->box_y, f->box_w, f->box_h});
  if (!u.priors.empty()) {
    r.mixture_kernels = u.max_kernels;
    r.mixture_priors = u.priors;
    r.mixture_means = u.means;
    r.mixture_sds = u.sds;
  }
  return r;
}

}  // namespace

GrayFrame ReadPng(const std::string& path, int fit_width, int fit_height) {
  return Translate([&] {
    GrayImage g = ReadPngGray(path);
    if (fit_width > 0 || fit_height > 0) {
      if (fit_width <= 0 || fit_height <= 0)
        Fail("read png '{}': the size to fit into must be positive, got {}x{}", path, fit_width, fit_height);
      g = FitImage(g, fit_width, fit_height, 0);
    }
    return GrayFrame{g.width, g.height, std::move(g.pixels)};
  });
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

Model Model::Load(const std::string& path) {
  return Translate([&] { return Model(std::make_unique<Impl>(Impl{LoadTrainedModel(path)})); });
}

void Model::Save(const std::string& path) const {
  Translate([&] { impl_->model.bank.Save(path); });
}

int Model::image_width() const { return impl_->model.width(); }
int Model::image_height() const { return impl_->model.height(); }

std::vector<std::string> Model::module_labels() const { return impl_->model.ModuleLabels(); }
std::vector<std::string> Model::classes() const { return impl_->model.Classes(); }
std::vector<double> Model::views() const { return impl_->model.Views(); }

std::string Model::DescribeJson() const { return DumpJson(DescribeBank(impl_->model.bank), 2); }

EstimateResult Model::Estimate(const std::uint8_t* images, std::size_t n, const EstimateSettings& settings) const {
  return Translate([&] {
    if (n > 0 && images == nullptr) Fail("estimate: {} images but no pixels (null pointer)", n);
    const TrainedModel& model = impl_->model;
    ModelFrames frames = NoFrames(model);
    GrayImage g(model.width(), model.height());
    for (std::size_t i = 0; i < n; ++i) {
      std::copy_n(images + i * g.pixels.size(), g.pixels.size(), g.pixels.data());
      AddFrame(model, g, fmt::format("image {}", i), &frames);
    }
    return ToResult(model, frames, EstimateFrames(model, frames, RequestOf(settings)));
  });
}

EstimateResult Model::EstimatePngs(const std::vector<std::string>& paths, const EstimateSettings& settings) const {
  return Translate([&] {
    const TrainedModel& model = impl_->model;
    ModelFrames frames = NoFrames(model);
    for (const std::string& path : paths) AddFrame(model, ReadPngGray(path), path, &frames);
    return ToResult(model, frames, EstimateFrames(model, frames, RequestOf(settings)));
  });
}

}  // namespace grasptune::api
