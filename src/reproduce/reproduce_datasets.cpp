// The named data sets of a reproduce run, cached by content.
#include <filesystem>

#include <fmt/format.h>

#include "dataset/dataset.h"
#include "hand/hand_model.h"
#include "experiments/run_cache.h"
#include "reproduce/reproduce_parts.h"
#include "util/archive.h"
#include "util/json_text.h"
#include "util/sha256.h"

namespace grasptune {

ReproduceDataset LoadReproduceDataset(const std::string& name, const GenerateOptions& g,
                                      const ReproduceOptions& options, const ReproduceProgress& progress) {
  GenerateOptions keyed = g;
  keyed.threads = 0;  // the thread count does not change the data
  const std::string json = keyed.ToJson();
  ReproduceDataset d;
  d.name = name;
  d.options = ParseJson(json);
  d.options_json = json;
  // The options name the hand by its path, or as "default" (whatever file
  // that resolves to): the mesh's content keys the data set and its runs.
  const std::filesystem::path hand = g.hand_path.empty() ? HandModel::DefaultPath() : std::filesystem::path(g.hand_path);
  d.hand_sha256 = Sha256OfFile(hand, "hand model");
  d.cache_key = json + "\nhand sha256 " + d.hand_sha256;
  d.views = g.azimuths_deg;
  d.classes = g.classes;
  // The file name hashes the options, the mesh and the code that generates
  // them: a change of the generator (a scatter model, say) that keeps the
  // options text must not reuse a data set of the old code.
  const std::string file_key = d.cache_key + "\n" + CodeIdentity();
  const auto path = std::filesystem::path(options.cache) / fmt::format("{}-{:016x}.h5", name, Fnv1a64(file_key.data(), file_key.size()));
  d.file = path.string();
  if (std::filesystem::exists(path)) {
    try {
      d.data = ReadDataset(path);
      d.note = fmt::format("{} frames from the cache {}", d.data.size(), path.string());
      return d;
    } catch (const Error& e) {
      if (progress)
        progress({ReproduceEvent::Kind::kWarning,
                  fmt::format("cached data set unusable ({}); generating it again", e.what())});
    }
  }
  std::filesystem::create_directories(std::filesystem::path(options.cache));
  const long total =
      long(g.classes.size() * g.azimuths_deg.size() * g.elevations_deg.size()) * g.actions * g.action.frames;
  GenerateSummary summary;
  if (progress) progress({ReproduceEvent::Kind::kGenerating, name, 0, total});
  d.data = GenerateDataset(g, &summary, [&](long done, long) {
    if (progress) progress({ReproduceEvent::Kind::kGenerating, name, done, total});
  });
  if (progress) progress({ReproduceEvent::Kind::kGenerating, name, total, total});
  WriteDataset(path, d.data);
  d.note = fmt::format("{} frames generated in {:.1f} s (cached as {})", d.data.size(), summary.seconds, path.string());
  return d;
}

}  // namespace grasptune
