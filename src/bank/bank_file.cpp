// ModuleBank model files: one util/archive of kind "system".
#include <nlohmann/json.hpp>

#include "bank/module_bank.h"
#include "pose/angles.h"
#include "bank/training_json.h"
#include "util/archive.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"
#include "util/version.h"

namespace grasptune {
namespace {

// Bumped whenever the fields below change. Every earlier format still loads
// (tests/bank/data/ keeps a file of formats 1 and 2): 1, the MDN and the
// forward MLP; 2, with the inverse model's linear skip path; 3, with the
// module's training pose range; 4, with the image normalisation. A file
// without a field is what it was then: no skip path, no clamp to a pose
// range, raw frames.
constexpr int64_t kBankFormat = 4;
constexpr int64_t kOldestBankFormat = 1;
constexpr int64_t kMaxModules = 100000;

}  // namespace

std::string ModuleBank::SaveToBytes() const {
  if (!extractor_) Fail("cannot save an empty module bank");
  ArchiveWriter w("system");
  w.I64("bank_format", kBankFormat);
  w.Str("grasptune_version", kVersion);
  w.Str("info", DumpJson(info_));
  SaveFeatureExtractor(*extractor_, w);
  normalizer_.Save(w);
  w.I64("modules", int64_t(modules_.size()));
  for (const auto& m : modules_) {
    ArchiveWriter c("module");
    c.Str("class", m.key.grasp_class);
    c.F64("azimuth_deg", m.key.azimuth_deg);
    c.F64("elevation_deg", m.key.elevation_deg);
    m.skip.Save(c, "skip");
    c.MatrixD("pose_min", m.pose_min);
    c.MatrixD("pose_max", m.pose_max);
    m.inverse.Save(c);
    m.forward.Save(c);
    c.Str("selection", DumpJson(SelectionToJson(m.selection)));
    w.Child("module", c);
  }
  return w.Bytes();
}

void ModuleBank::Save(const std::filesystem::path& path) const {
  CheckWritable(path, "model file");
  WriteFileAtomic(path, SaveToBytes());
}

ModuleBank ModuleBank::Load(const std::filesystem::path& path) {
  return LoadFromBytes(ReadFile(path, "model file"), path.string());
}

ModuleBank ModuleBank::LoadFromBytes(const std::string& bytes, const std::string& source) {
  ArchiveReader r(bytes, "system", source);
  const int64_t format = r.I64("bank_format");
  if (format < kOldestBankFormat || format > kBankFormat)
    Fail("model file '{}' has system format {}, this grasptune reads formats {} to {}{}", source, format,
         kOldestBankFormat, kBankFormat, format > kBankFormat ? " (written by a newer grasptune?)" : "");
  r.Str("grasptune_version");  // informative only; the format number decides compatibility
  nlohmann::json info;
  try {
    info = ParseJson(r.Str("info"));
  } catch (const nlohmann::json::exception& e) {
    Fail("model file '{}': its info record is not JSON ({})", source, e.what());
  }
  std::unique_ptr<FeatureExtractor> fe = LoadFeatureExtractor(r);
  FrameNormalizer normalizer = format >= 4 ? FrameNormalizer::Load(r) : FrameNormalizer();
  const int64_t count = r.I64("modules");
  if (count < 1 || count > kMaxModules) Fail("model file '{}' is corrupt (module count {})", source, count);
  std::vector<Module> modules;
  for (int64_t i = 0; i < count; ++i) {
    ArchiveReader c = r.Child("module", "module");
    Module m;
    m.key.grasp_class = c.Str("class");
    m.key.azimuth_deg = c.F64("azimuth_deg");
    m.key.elevation_deg = c.F64("elevation_deg");
    if (format >= 2) m.skip.Load(c, "skip");
    if (format >= 3) {
      m.pose_min = c.MatrixD("pose_min");
      m.pose_max = c.MatrixD("pose_max");
    }
    if (m.pose_min.size() != m.pose_max.size() || (m.pose_min.size() && (m.pose_min.rows() != 1 || m.pose_min.cols() != kNumAngles)) ||
        !m.pose_min.allFinite() || !m.pose_max.allFinite() || (m.pose_min.array() > m.pose_max.array()).any())
      Fail("model file '{}': module {} has an invalid pose range", source, m.key.Label());
    m.inverse = Mdn::Load(c);
    m.forward = Mlp::Load(c);
    if (!m.skip.empty() && (m.skip.inputs() != m.inverse.inputs() || m.skip.outputs() != m.inverse.outputs()))
      Fail("model file '{}': module {} has a {}x{} skip path for a {} -> {} MDN", source, m.key.Label(),
           m.skip.inputs(), m.skip.outputs(), m.inverse.inputs(), m.inverse.outputs());
    try {
      m.selection = SelectionFromJson(ParseJson(c.Str("selection")), c.source());
    } catch (const nlohmann::json::parse_error& e) {
      Fail("model file '{}': module {} selection is not JSON ({})", source, m.key.Label(), e.what());
    }
    modules.push_back(std::move(m));
  }
  return ModuleBank(std::move(fe), std::move(modules), std::move(info), std::move(normalizer));
}

}  // namespace grasptune
