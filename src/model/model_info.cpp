#include "model/model_info.h"

#include "util/error.h"

namespace grasptune {
namespace {

// The field `key` of `j` read as T; Error naming the file and field otherwise.
class Fields {
 public:
  Fields(const nlohmann::json& j, const std::string& source, std::string where)
      : j_(j), source_(source), where_(std::move(where)) {
    if (!j_.is_object()) Fail("model '{}': {} is not a JSON object", source_, where_.empty() ? "its info record" : where_);
  }

  const nlohmann::json& At(const char* key, bool (nlohmann::json::*is)() const noexcept, const char* kind) const {
    const auto it = j_.find(key);
    if (it == j_.end()) Fail("model '{}': its info record has no field '{}{}'", source_, where_, key);
    if (!((*it).*is)()) Fail("model '{}': field '{}{}' must be {}, got {}", source_, where_, key, kind, it->dump());
    return *it;
  }
  int PositiveInt(const char* key) const {
    const nlohmann::json& v = At(key, &nlohmann::json::is_number_integer, "a positive integer");
    if (v.get<int64_t>() < 1 || v.get<int64_t>() > (1 << 20))
      Fail("model '{}': field '{}{}' must be a positive integer, got {}", source_, where_, key, v.dump());
    return int(v.get<int64_t>());
  }
  uint64_t Unsigned(const char* key) const {
    return At(key, &nlohmann::json::is_number_unsigned, "a non-negative integer").get<uint64_t>();
  }
  double Number(const char* key) const { return At(key, &nlohmann::json::is_number, "a number").get<double>(); }
  std::string String(const char* key) const { return At(key, &nlohmann::json::is_string, "a string").get<std::string>(); }
  const nlohmann::json& Object(const char* key) const { return At(key, &nlohmann::json::is_object, "an object"); }
  std::vector<std::string> Strings(const char* key) const {
    std::vector<std::string> out;
    for (const auto& v : At(key, &nlohmann::json::is_array, "a list of names")) {
      if (!v.is_string()) Fail("model '{}': field '{}{}' must be a list of names, holds {}", source_, where_, key, v.dump());
      out.push_back(v.get<std::string>());
    }
    return out;
  }
  std::vector<double> Numbers(const char* key) const {
    std::vector<double> out;
    for (const auto& v : At(key, &nlohmann::json::is_array, "a list of numbers")) {
      if (!v.is_number()) Fail("model '{}': field '{}{}' must be a list of numbers, holds {}", source_, where_, key, v.dump());
      out.push_back(v.get<double>());
    }
    return out;
  }
  std::map<std::string, std::vector<int>> Actions(const char* key) const {
    std::map<std::string, std::vector<int>> out;
    for (const auto& [name, list] : Object(key).items()) {
      auto& actions = out[name];
      if (!list.is_array()) Fail("model '{}': field '{}{}.{}' must be a list of actions", source_, where_, key, name);
      for (const auto& v : list) {
        if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() > (1 << 30))
          Fail("model '{}': field '{}{}.{}' must be a list of action indices, holds {}", source_, where_, key, name,
               v.dump());
        actions.push_back(int(v.get<int64_t>()));
      }
    }
    return out;
  }

 private:
  const nlohmann::json& j_;
  const std::string& source_;
  std::string where_;
};

}  // namespace

ModelInfo ModelInfo::FromJson(const nlohmann::json& j, const std::string& source) {
  const Fields f(j, source, "");
  ModelInfo info;
  info.image_width = f.PositiveInt("image_width");
  info.image_height = f.PositiveInt("image_height");
  info.classes = f.Strings("classes");
  info.views = f.Numbers("views");
  info.elevation = f.Number("elevation");
  info.components = f.PositiveInt("components");
  info.features = f.String("features");
  info.seed = f.Unsigned("seed");
  const Fields split(f.Object("split"), source, "split.");
  info.split.sizes = split.String("split");
  info.split.seed = split.Unsigned("seed");
  info.split.train = split.Actions("train");
  info.split.validation = split.Actions("validation");
  info.split.test = split.Actions("test");
  info.train_options = f.Object("train_options");
  const auto dataset = j.find("dataset");
  if (dataset != j.end()) info.dataset = f.Object("dataset");
  return info;
}

}  // namespace grasptune
