#include "features/feature_extractor.h"

#include <fmt/format.h>

#include "features/autoassociative.h"
#include "features/hog_pca.h"
#include "features/pca.h"
#include "util/error.h"

namespace grasptune {
namespace {

// The registry: a new extractor is one file plus one row here.
struct Kind {
  const char* name;
  const char* description;
  std::unique_ptr<FeatureExtractor> (*make)(const FeatureSpec&);
  std::unique_ptr<FeatureExtractor> (*load)(ArchiveReader&);
};

const Kind kKinds[] = {
    {"pca", "PCA of the pixels (the paper's FE module)",
     [](const FeatureSpec& s) -> std::unique_ptr<FeatureExtractor> { return std::make_unique<Pca>(s.components); },
     [](ArchiveReader& in) -> std::unique_ptr<FeatureExtractor> { return Pca::Load(in); }},
    {"autoassociative", "linear autoassociative network (the paper's PCA network)",
     [](const FeatureSpec& s) -> std::unique_ptr<FeatureExtractor> {
       return std::make_unique<Autoassociative>(s.components);
     },
     [](ArchiveReader& in) -> std::unique_ptr<FeatureExtractor> { return Autoassociative::Load(in); }},
    {"hog-pca", "HOG (9 bins, 8x8 cells, 2x2 blocks, L2-Hys) reduced by PCA",
     [](const FeatureSpec& s) -> std::unique_ptr<FeatureExtractor> {
       return std::make_unique<HogPca>(s.height, s.width, s.components);
     },
     [](ArchiveReader& in) -> std::unique_ptr<FeatureExtractor> { return HogPca::Load(in); }},
};

std::string KnownNames() {
  std::string s;
  for (const Kind& k : kKinds) s += std::string(s.empty() ? "" : ", ") + k.name;
  return s;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> FeatureExtractorNames() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const Kind& k : kKinds) v.emplace_back(k.name, k.description);
  return v;
}

std::unique_ptr<FeatureExtractor> MakeFeatureExtractor(const FeatureSpec& spec) {
  if (spec.components < 1) Fail("feature extractor '{}': components must be positive (got {})", spec.name, spec.components);
  for (const Kind& k : kKinds)
    if (spec.name == k.name) return k.make(spec);
  Fail("unknown feature extractor '{}' (known: {})", spec.name, KnownNames());
}

void SaveFeatureExtractor(const FeatureExtractor& fe, ArchiveWriter& out) {
  ArchiveWriter child(fe.name());
  fe.Save(child);
  out.Child("extractor", child);
}

std::unique_ptr<FeatureExtractor> LoadFeatureExtractor(ArchiveReader& in) {
  ArchiveReader child = in.Child("extractor", "");
  for (const Kind& k : kKinds)
    if (child.kind() == k.name) return k.load(child);
  Fail("model file '{}': unknown feature extractor '{}' (known: {})", in.source(), child.kind(), KnownNames());
}

std::unique_ptr<FeatureExtractor> CloneFeatureExtractor(const FeatureExtractor& fe) {
  ArchiveWriter w("features");
  SaveFeatureExtractor(fe, w);
  ArchiveReader r(w.Bytes(), "features", "copy of the " + fe.name() + " extractor");
  return LoadFeatureExtractor(r);
}

}  // namespace grasptune
