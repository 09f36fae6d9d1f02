// The inference API (include/grasptune/model.h) over ModuleBank.
#include <algorithm>

#include "api/api_impl.h"
#include "bank/bank_description.h"
#include "bank/uncertainty.h"
#include "hand/angles.h"
#include "util/json_text.h"
#include "util/version.h"

namespace grasptune::api {

const char* Version() { return kVersion; }

std::vector<std::string> JointNames() {
  std::vector<std::string> names;
  for (auto n : AngleNames()) names.emplace_back(n);
  return names;
}

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

Model WrapBank(ModuleBank bank, const std::string& source) {
  auto impl = std::make_unique<Model::Impl>();
  impl->bank = std::move(bank);
  impl->width = impl->bank.info().value("image_width", 98);
  impl->height = impl->bank.info().value("image_height", 135);
  if (impl->width * impl->height != impl->bank.pixels())
    Fail("model '{}' records {}x{} images but its extractor reads {} pixels", source, impl->width, impl->height,
         impl->bank.pixels());
  return Model(std::move(impl));
}

Model Model::Load(const std::string& path) {
  return Translate([&] { return WrapBank(ModuleBank::Load(path), path); });
}

void Model::Save(const std::string& path) const {
  Translate([&] { impl_->bank.Save(path); });
}

int Model::image_width() const { return impl_->width; }
int Model::image_height() const { return impl_->height; }

std::vector<std::string> Model::module_labels() const {
  std::vector<std::string> labels;
  for (const Module& m : impl_->bank.modules()) labels.push_back(m.key.Label());
  return labels;
}

std::string Model::DescribeJson() const { return DumpJson(DescribeBank(impl_->bank), 2); }

EstimateResult Model::Estimate(const std::uint8_t* images, std::size_t n, const EstimateSettings& settings) const {
  return Translate([&] {
    if (n > 0 && images == nullptr) Fail("estimate: {} images but no pixels (null pointer)", n);
    EstimateOptions options;
    options.threads = settings.threads;
    if (settings.soft_temperature > 0) {
      options.soft_combination = true;
      options.temperature = settings.soft_temperature;
    }
    std::string why;
    if (!options.IsValid(&why)) Fail("estimate: {}", why);
    const ModuleBank& bank = impl_->bank;
    const Estimates e = bank.Estimate(images, n, options);
    const EstimateUncertainty u = ComputeUncertainty(bank, e);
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
    return r;
  });
}

}  // namespace grasptune::api
