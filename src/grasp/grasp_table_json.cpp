#include "grasp/grasp_table_json.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <string_view>

#include <fmt/ranges.h>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_text.h"

namespace grasptune {

// data/grasp_classes.json, embedded by CMake (cmake/builtin_grasp_table.cpp.in).
extern const char kBuiltinGraspTableJson[];

namespace {

using nlohmann::json;

constexpr int kFormat = 1;
constexpr const char* kBuiltinSource = "data/grasp_classes.json (built in)";

const std::array<const char*, kNumDigits> kDigitNames = {"thumb", "index", "middle", "ring", "pinky"};
const std::array<const char*, 2> kShapeNames = {"sphere", "cylinder"};
const std::array<const char*, 3> kPlacementNames = {"palm", "pads", "index_side"};

const char* PlacementName(Placement p) { return kPlacementNames[int(p)]; }

template <size_t N>
std::string JoinNames(const std::array<const char*, N>& names) {
  std::string out;
  for (const char* n : names) out += fmt::format("{}\"{}\"", out.empty() ? "" : ", ", n);
  return out;
}

// Names the class being read in every message: "class \"TP\" (varied entry 0)".
class ClassContext {
 public:
  ClassContext(const std::string& source, const char* list, size_t index)
      : source_(source), where_(fmt::format("class ({} entry {})", list, index)), list_(list), index_(index) {}
  void Named(const std::string& name) { where_ = fmt::format("class \"{}\" ({} entry {})", name, list_, index_); }

  [[noreturn]] void Fail(std::string_view field, const std::string& message) const {
    throw Error(fmt::format("grasp table {}: {}: field \"{}\": {}", source_, where_, field, message));
  }
  [[noreturn]] void FailWhole(const std::string& message) const {
    throw Error(fmt::format("grasp table {}: {}: {}", source_, where_, message));
  }

  double Number(const json& v, std::string_view field) const {
    if (!v.is_number()) Fail(field, fmt::format("expected a number, got {}", v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) Fail(field, "not a finite number");
    return x;
  }
  std::string String(const json& v, std::string_view field) const {
    if (!v.is_string()) Fail(field, fmt::format("expected a string, got {}", v.type_name()));
    return v.get<std::string>();
  }
  bool Bool(const json& v, std::string_view field) const {
    if (!v.is_boolean()) Fail(field, fmt::format("expected true or false, got {}", v.type_name()));
    return v.get<bool>();
  }
  template <size_t N>
  int Name(const json& v, std::string_view field, const std::array<const char*, N>& names, const char* what) const {
    const std::string s = String(v, field);
    for (size_t i = 0; i < N; ++i)
      if (s == names[i]) return int(i);
    Fail(field, fmt::format("unknown {} \"{}\" (known: {})", what, s, JoinNames(names)));
  }

 private:
  std::string source_, where_;
  const char* list_;
  size_t index_;
};

// A posture: an object keyed by the 16 joint names (pose/angles.h), or an
// array of 16 angles in that order; degrees, within the hand's joint limits.
JointAngles ParsePosture(const json& v, const char* field, const ClassContext& cx) {
  JointAngles a = JointAngles::Zero();
  const auto& names = AngleNames();
  if (v.is_array()) {
    if (v.size() != size_t(kNumAngles))
      cx.Fail(field, fmt::format("expected {} angles, got {}", kNumAngles, v.size()));
    for (int i = 0; i < kNumAngles; ++i) a[i] = cx.Number(v[size_t(i)], fmt::format("{}[{}]", field, i));
  } else if (v.is_object()) {
    for (const auto& [key, value] : v.items()) {
      auto it = std::find(names.begin(), names.end(), key);
      if (it == names.end())
        cx.Fail(field, fmt::format("unknown joint \"{}\" (joints: {})", key, fmt::join(names, ", ")));
      a[it - names.begin()] = cx.Number(value, fmt::format("{}.{}", field, key));
    }
    for (const auto& name : names)
      if (!v.contains(std::string(name)))
        cx.Fail(field, fmt::format("missing joint \"{}\" (all {} angles are required, got {})", name, kNumAngles,
                                   v.size()));
  } else {
    cx.Fail(field, fmt::format("expected an object of {} joint angles or an array of {}, got {}", kNumAngles,
                               kNumAngles, v.type_name()));
  }
  const auto& lim = AngleLimits();
  for (int i = 0; i < kNumAngles; ++i)
    if (!(a[i] >= lim[i].lo && a[i] <= lim[i].hi))
      cx.Fail(field, fmt::format("{} = {} deg is outside the joint's range [{}, {}]", names[i], a[i], lim[i].lo,
                                 lim[i].hi));
  return a;
}

template <size_t N>
void ParseVector(const json& v, const char* field, double (&out)[N], const ClassContext& cx) {
  if (!v.is_array() || v.size() != N)
    cx.Fail(field, fmt::format("expected an array of {} numbers, got {}", N,
                               v.is_array() ? fmt::format("{} values", v.size()) : std::string(v.type_name())));
  for (size_t i = 0; i < N; ++i) out[i] = cx.Number(v[i], fmt::format("{}[{}]", field, i));
}

bool ValidName(const std::string& s) {
  return !s.empty() && s.size() <= 32 &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_' || c == '-'; });
}

GraspClass ParseClass(const json& j, const std::string& source, GraspProtocol protocol, size_t index) {
  const char* list = GraspProtocolToString(protocol);
  ClassContext cx(source, list, index);
  if (!j.is_object()) cx.FailWhole(fmt::format("expected an object, got {}", j.type_name()));
  static const std::set<std::string> known = {
      "name",  "description", "notes",          "shape",           "min_size_mm",     "max_size_mm",
      "cylinder_length_mm",   "contact_digits", "placement",       "open",            "closed",
      "wrap",  "proximal_first", "object_offset_mm", "object_axis_deg", "open_sd_deg", "curl_sd_deg",
      "rest_sd_deg"};
  auto required = [&](const char* field) -> const json& {
    auto it = j.find(field);
    if (it == j.end()) cx.Fail(field, "missing (required)");
    return *it;
  };
  auto optional = [&](const char* field) -> const json* {
    auto it = j.find(field);
    return it == j.end() ? nullptr : &*it;
  };

  GraspClass g;
  g.name = cx.String(required("name"), "name");
  if (!ValidName(g.name))
    cx.Fail("name", fmt::format("\"{}\" is not a class code (1-32 letters, digits, '_' or '-')", g.name));
  cx.Named(g.name);
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) cx.Fail(key, fmt::format("unknown field (known: {})", fmt::join(known, ", ")));

  if (const json* v = optional("description")) g.description = cx.String(*v, "description");
  if (const json* v = optional("notes")) cx.String(*v, "notes");  // for readers of the file only
  g.shape = ObjectShape(cx.Name(required("shape"), "shape", kShapeNames, "shape"));
  g.min_size_mm = cx.Number(required("min_size_mm"), "min_size_mm");
  g.max_size_mm = cx.Number(required("max_size_mm"), "max_size_mm");
  if (!(g.min_size_mm > 0)) cx.Fail("min_size_mm", fmt::format("must be positive, got {}", g.min_size_mm));
  if (!(g.max_size_mm > 0)) cx.Fail("max_size_mm", fmt::format("must be positive, got {}", g.max_size_mm));
  if (g.min_size_mm > g.max_size_mm)
    cx.Fail("max_size_mm", fmt::format("{} is less than min_size_mm {}", g.max_size_mm, g.min_size_mm));
  if (g.shape == ObjectShape::kCylinder) {
    g.cylinder_length_mm = cx.Number(required("cylinder_length_mm"), "cylinder_length_mm");
    if (!(g.cylinder_length_mm > 0))
      cx.Fail("cylinder_length_mm", fmt::format("must be positive, got {}", g.cylinder_length_mm));
  } else if (optional("cylinder_length_mm")) {
    cx.Fail("cylinder_length_mm", "only for cylinders (the shape is \"sphere\")");
  }

  const json& digits = required("contact_digits");
  if (!digits.is_array()) cx.Fail("contact_digits", fmt::format("expected an array of digit names, got {}",
                                                                digits.type_name()));
  if (digits.empty()) cx.Fail("contact_digits", "empty (at least one digit must touch the object)");
  for (size_t i = 0; i < digits.size(); ++i) {
    const Digit d = Digit(cx.Name(digits[i], fmt::format("contact_digits[{}]", i), kDigitNames, "digit"));
    if (g.MakesContact(d))
      cx.Fail(fmt::format("contact_digits[{}]", i), fmt::format("\"{}\" given twice", kDigitNames[int(d)]));
    g.contact_digits.push_back(d);
  }
  g.placement = Placement(cx.Name(required("placement"), "placement", kPlacementNames, "placement"));
  g.open = ParsePosture(required("open"), "open", cx);
  g.closed = ParsePosture(required("closed"), "closed", cx);
  if (const json* v = optional("wrap")) g.wrap = cx.Bool(*v, "wrap");
  if (const json* v = optional("proximal_first")) g.proximal_first = cx.Bool(*v, "proximal_first");
  if (const json* v = optional("object_offset_mm")) ParseVector(*v, "object_offset_mm", g.object_offset_mm, cx);
  if (const json* v = optional("object_axis_deg")) ParseVector(*v, "object_axis_deg", g.object_axis_deg, cx);
  auto sd = [&](const char* field, double& out) {
    if (const json* v = optional(field)) {
      out = cx.Number(*v, field);
      if (out < 0) cx.Fail(field, fmt::format("must be 0 or more, got {}", out));
    }
  };
  sd("open_sd_deg", g.open_sd_deg);
  sd("curl_sd_deg", g.curl_sd_deg);
  sd("rest_sd_deg", g.rest_sd_deg);

  // The paper protocol grasps one object per class at a fixed offset.
  if (protocol == GraspProtocol::kPaper) {
    if (g.min_size_mm != g.max_size_mm)
      cx.Fail("max_size_mm", fmt::format("a paper-protocol class grasps one object: must equal min_size_mm {}, got {}",
                                         g.min_size_mm, g.max_size_mm));
    if (g.placement == Placement::kIndexSide)
      cx.Fail("placement", "\"index_side\" is not available in the paper protocol (use \"palm\" or \"pads\")");
  }
  return g;
}

std::vector<GraspClass> ParseList(const json& list, const std::string& source, GraspProtocol protocol) {
  const char* name = GraspProtocolToString(protocol);
  if (!list.is_array())
    Fail("grasp table {}: field \"{}\": expected an array of classes, got {}", source, name, list.type_name());
  std::vector<GraspClass> out;
  for (size_t i = 0; i < list.size(); ++i) {
    GraspClass g = ParseClass(list[i], source, protocol, i);
    for (size_t k = 0; k < out.size(); ++k)
      if (out[k].name == g.name)
        Fail("grasp table {}: class \"{}\" ({} entry {}): field \"name\": duplicate of {} entry {}", source, g.name,
             name, i, name, k);
    out.push_back(std::move(g));
  }
  return out;
}

// 1-based line and column of byte `pos` of `text`.
std::pair<size_t, size_t> LineColumn(const std::string& text, size_t pos) {
  pos = std::min(pos, text.size());
  size_t line = 1, column = 1;
  for (size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return {line, column};
}

}  // namespace

GraspTable ParseGraspTable(const std::string& text, const std::string& source) {
  json j;
  try {
    j = ParseJson(text);
  } catch (const json::parse_error& e) {
    // e.byte is 1-based: the byte after the last one read.
    const auto [line, column] = LineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string why = e.what();
    if (auto colon = why.rfind(": "); colon != std::string::npos) why = why.substr(colon + 2);
    Fail("grasp table {}: not valid JSON at line {}, column {}: {}", source, line, column, why);
  } catch (const json::exception& e) {  // a number too large for a double, for one
    std::string why = e.what();
    if (auto bracket = why.find("] "); bracket != std::string::npos) why = why.substr(bracket + 2);
    Fail("grasp table {}: not valid JSON: {}", source, why);
  }
  if (!j.is_object()) Fail("grasp table {}: expected a JSON object, got {}", source, j.type_name());
  for (const auto& [key, value] : j.items())
    if (key != "format" && key != "notes" && key != "varied" && key != "paper")
      Fail("grasp table {}: unknown top-level field \"{}\" (known: format, notes, varied, paper)", source, key);
  auto format = j.find("format");
  if (format == j.end()) Fail("grasp table {}: field \"format\": missing (required; this grasptune reads {})", source, kFormat);
  if (!format->is_number_integer() || format->get<long long>() != kFormat)
    Fail("grasp table {}: field \"format\": expected {}, got {}", source, kFormat, DumpJson(*format));
  if (auto notes = j.find("notes"); notes != j.end() && !notes->is_string())
    Fail("grasp table {}: field \"notes\": expected a string, got {}", source, notes->type_name());
  if (!j.contains("varied") && !j.contains("paper"))
    Fail("grasp table {}: no classes (give a \"varied\" or a \"paper\" list, or both)", source);
  GraspTable t;
  if (j.contains("varied")) t.varied = ParseList(j["varied"], source, GraspProtocol::kVaried);
  if (j.contains("paper")) t.paper = ParseList(j["paper"], source, GraspProtocol::kPaper);
  return t;
}

GraspTable ReadGraspTableFile(const std::filesystem::path& path) {
  return ParseGraspTable(ReadFile(path, "grasp table"), path.string());
}

const GraspTable& BuiltinGraspTable() {
  static const GraspTable table = [] {
    GraspTable t = ParseGraspTable(kBuiltinGraspTableJson, kBuiltinSource);
    GT_CHECK(!t.varied.empty() && !t.paper.empty());
    return t;
  }();
  return table;
}

GraspTable LoadGraspTable(const std::filesystem::path& path) {
  return MergeGraspTables(BuiltinGraspTable(), ReadGraspTableFile(path));
}

json GraspClassToJson(const GraspClass& g) {
  auto posture = [](const JointAngles& a) {
    json p = json::object();
    for (int i = 0; i < kNumAngles; ++i) p[std::string(AngleNames()[i])] = a[i];
    return p;
  };
  json j;
  j["name"] = g.name;
  j["description"] = g.description;
  j["shape"] = kShapeNames[int(g.shape)];
  j["min_size_mm"] = g.min_size_mm;
  j["max_size_mm"] = g.max_size_mm;
  if (g.shape == ObjectShape::kCylinder) j["cylinder_length_mm"] = g.cylinder_length_mm;
  j["contact_digits"] = json::array();
  for (Digit d : g.contact_digits) j["contact_digits"].push_back(kDigitNames[int(d)]);
  j["placement"] = PlacementName(g.placement);
  j["open"] = posture(g.open);
  j["closed"] = posture(g.closed);
  j["wrap"] = g.wrap;
  j["proximal_first"] = g.proximal_first;
  j["object_offset_mm"] = {g.object_offset_mm[0], g.object_offset_mm[1], g.object_offset_mm[2]};
  j["object_axis_deg"] = {g.object_axis_deg[0], g.object_axis_deg[1]};
  j["open_sd_deg"] = g.open_sd_deg;
  j["curl_sd_deg"] = g.curl_sd_deg;
  j["rest_sd_deg"] = g.rest_sd_deg;
  return j;
}

}  // namespace grasptune
