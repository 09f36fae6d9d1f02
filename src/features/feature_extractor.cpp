#include "features/feature_extractor.h"

#include "features/autoassociative.h"
#include "features/pca.h"
#include "util/error.h"

namespace grasptune {

void SaveFeatureExtractor(const FeatureExtractor& fe, ArchiveWriter& out) {
  ArchiveWriter child(fe.name());
  fe.Save(child);
  out.Child("extractor", child);
}

std::unique_ptr<FeatureExtractor> LoadFeatureExtractor(ArchiveReader& in) {
  ArchiveReader child = in.Child("extractor", "");
  if (child.kind() == "pca") return Pca::Load(child);
  if (child.kind() == "autoassociative") return Autoassociative::Load(child);
  Fail("model file '{}': unknown feature extractor '{}'", in.source(), child.kind());
}

}  // namespace grasptune
