// Every mistake in a grasp table file is an Error naming the file, the class
// and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "grasp/grasp_table_json.h"
#include "util/error.h"
#include "util/json_text.h"
#include "../common/test_support.h"

namespace grasptune {
namespace {

using nlohmann::json;

// A valid tripod entry; each case below breaks one thing.
json Tripod() {
  json g = GraspClassToJson(FindGraspClass("PG"));
  g["name"] = "TP";
  g["shape"] = "sphere";
  g.erase("cylinder_length_mm");
  g["min_size_mm"] = 20;
  g["max_size_mm"] = 35;
  g["contact_digits"] = {"thumb", "index", "middle"};
  return g;
}

std::string ErrorOf(const std::string& text, const std::string& source = "my.json") {
  const std::string e = test_support::ErrorOf([&] { ParseGraspTable(text, source); });
  if (e.empty()) ADD_FAILURE() << "no error for " << text;
  return e;
}

std::string ClassError(const std::function<void(json&)>& edit, const char* list = "varied") {
  json g = Tripod();
  edit(g);
  return ErrorOf(DumpJson(json({{"format", 1}, {list, {g}}})));
}

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << "\"" << (msg) << "\" lacks " << (part)

void ExpectNames(const std::string& msg, const std::string& cls, const std::string& field) {
  EXPECT_HAS(msg, "grasp table my.json: ");
  EXPECT_HAS(msg, cls);
  EXPECT_HAS(msg, "field \"" + field + "\"");
}

struct Case {
  const char* what;
  std::function<void(json&)> edit;
  const char* field;
  const char* detail;
};

TEST(GraspTableValidation, EachBadFieldNamesFileClassAndField) {
  const std::string tp = "class \"TP\" (varied entry 0)";
  const std::vector<Case> cases = {
      {"unknown field", [](json& g) { g["colour"] = "red"; }, "colour", "unknown field"},
      {"description type", [](json& g) { g["description"] = 3; }, "description", "expected a string, got number"},
      {"notes type", [](json& g) { g["notes"] = json::array(); }, "notes", "expected a string"},
      {"unknown shape", [](json& g) { g["shape"] = "cube"; }, "shape", "unknown shape \"cube\""},
      {"shape type", [](json& g) { g["shape"] = 1; }, "shape", "expected a string"},
      {"missing shape", [](json& g) { g.erase("shape"); }, "shape", "missing"},
      {"missing min size", [](json& g) { g.erase("min_size_mm"); }, "min_size_mm", "missing"},
      {"size type", [](json& g) { g["min_size_mm"] = "20"; }, "min_size_mm", "expected a number, got string"},
      {"size bool", [](json& g) { g["max_size_mm"] = true; }, "max_size_mm", "expected a number, got boolean"},
      {"negative size", [](json& g) { g["min_size_mm"] = -1; }, "min_size_mm", "must be positive"},
      {"zero size", [](json& g) { g["min_size_mm"] = 0, g["max_size_mm"] = 0; }, "min_size_mm", "must be positive"},
      {"min above max", [](json& g) { g["min_size_mm"] = 40; }, "max_size_mm", "less than min_size_mm 40"},
      {"cylinder without length", [](json& g) { g["shape"] = "cylinder"; }, "cylinder_length_mm", "missing"},
      {"cylinder length zero", [](json& g) { g["shape"] = "cylinder", g["cylinder_length_mm"] = 0; },
       "cylinder_length_mm", "must be positive"},
      {"sphere with length", [](json& g) { g["cylinder_length_mm"] = 50; }, "cylinder_length_mm",
       "only for cylinders"},
      {"unknown digit", [](json& g) { g["contact_digits"] = {"thumb", "toe"}; }, "contact_digits[1]",
       "unknown digit \"toe\""},
      {"digit twice", [](json& g) { g["contact_digits"] = {"thumb", "thumb"}; }, "contact_digits[1]", "twice"},
      {"no digits", [](json& g) { g["contact_digits"] = json::array(); }, "contact_digits", "empty"},
      {"digits type", [](json& g) { g["contact_digits"] = "thumb"; }, "contact_digits", "expected an array"},
      {"unknown placement", [](json& g) { g["placement"] = "fist"; }, "placement", "unknown placement \"fist\""},
      {"missing placement", [](json& g) { g.erase("placement"); }, "placement", "missing"},
      {"15 angles", [](json& g) { g["open"] = std::vector<double>(15, 0.0); }, "open", "expected 16 angles, got 15"},
      {"17 angles", [](json& g) { g["closed"] = std::vector<double>(17, 0.0); }, "closed", "expected 16 angles, got 17"},
      {"missing joint", [](json& g) { g["open"].erase("pinky_abd"); }, "open", "missing joint \"pinky_abd\""},
      {"unknown joint", [](json& g) { g["open"]["wrist"] = 0; }, "open", "unknown joint \"wrist\""},
      {"angle type", [](json& g) { g["closed"]["index_pip"] = "90"; }, "closed.index_pip", "expected a number"},
      {"array angle type", [](json& g) { g["open"] = std::vector<double>(16, 0.0), g["open"][3] = nullptr; },
       "open[3]", "expected a number, got null"},
      {"angle above range", [](json& g) { g["closed"]["index_pip"] = 130; }, "closed",
       "index_pip = 130 deg is outside the joint's range [0, 110]"},
      {"angle below range", [](json& g) { g["open"]["thumb_cmc_flex"] = -40; }, "open",
       "thumb_cmc_flex = -40 deg is outside"},
      {"posture type", [](json& g) { g["open"] = 0; }, "open", "expected an object of 16 joint angles"},
      {"missing posture", [](json& g) { g.erase("closed"); }, "closed", "missing"},
      {"wrap type", [](json& g) { g["wrap"] = "yes"; }, "wrap", "expected true or false"},
      {"proximal_first type", [](json& g) { g["proximal_first"] = 1; }, "proximal_first", "expected true or false"},
      {"offset size", [](json& g) { g["object_offset_mm"] = {1, 2}; }, "object_offset_mm",
       "expected an array of 3 numbers, got 2 values"},
      {"axis type", [](json& g) { g["object_axis_deg"] = {1, "x"}; }, "object_axis_deg[1]", "expected a number"},
      {"negative sd", [](json& g) { g["curl_sd_deg"] = -1; }, "curl_sd_deg", "must be 0 or more"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string msg = ClassError(c.edit);
    ExpectNames(msg, tp, c.field);
    EXPECT_HAS(msg, c.detail);
  }
}

TEST(GraspTableValidation, TheNameItselfIsChecked) {
  const std::string entry = "class (varied entry 0)";
  std::string msg = ClassError([](json& g) { g.erase("name"); });
  ExpectNames(msg, entry, "name");
  EXPECT_HAS(msg, "missing");
  msg = ClassError([](json& g) { g["name"] = 7; });
  ExpectNames(msg, entry, "name");
  EXPECT_HAS(msg, "expected a string, got number");
  msg = ClassError([](json& g) { g["name"] = "T,P"; });  // would break --classes lists
  ExpectNames(msg, entry, "name");
  EXPECT_HAS(msg, "not a class code");
  msg = ClassError([](json& g) { g["name"] = ""; });
  ExpectNames(msg, entry, "name");
}

TEST(GraspTableValidation, NonFiniteAngle) {
  json g = Tripod();
  g["open"] = std::vector<double>(16, 0.0);
  std::string text = DumpJson(json({{"format", 1}, {"varied", {g}}}));
  // 1e999 overflows a double: not a usable angle.
  const std::string zeros = "[0.0,0.0,0.0,";
  const size_t at = text.find(zeros);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, zeros.size(), "[0.0,0.0,1e999,");
  const std::string msg = ErrorOf(text);
  EXPECT_HAS(msg, "grasp table my.json: ");
  // nlohmann-json's parser rejects it, naming the number.
  EXPECT_HAS(msg, "not valid JSON");
  EXPECT_HAS(msg, "1e999");
}

TEST(GraspTableValidation, PaperClassesGraspOneObject) {
  std::string msg = ClassError([](json&) {}, "paper");  // 20-35 mm: a size range
  ExpectNames(msg, "class \"TP\" (paper entry 0)", "max_size_mm");
  EXPECT_HAS(msg, "must equal min_size_mm 20");
  msg = ClassError([](json& g) { g["max_size_mm"] = 20, g["placement"] = "index_side"; }, "paper");
  ExpectNames(msg, "class \"TP\" (paper entry 0)", "placement");
  // The same entry with one size is a valid paper class.
  json g = Tripod();
  g["max_size_mm"] = 20;
  const GraspTable t = ParseGraspTable(DumpJson(json({{"format", 1}, {"paper", {g}}})), "my.json");
  ASSERT_EQ(t.paper.size(), 1u);
  EXPECT_TRUE(t.varied.empty());
}

TEST(GraspTableValidation, DuplicateNamesInOneFile) {
  json a = Tripod(), b = Tripod();
  b["min_size_mm"] = 25;
  const std::string msg = ErrorOf(DumpJson(json({{"format", 1}, {"varied", {a, Tripod(), b}}})));
  ExpectNames(msg, "class \"TP\" (varied entry 1)", "name");
  EXPECT_HAS(msg, "duplicate of varied entry 0");
  // The same name in both protocols' lists is fine (as PG and WH are built in).
  a["max_size_mm"] = 20;
  EXPECT_NO_THROW(ParseGraspTable(DumpJson(json({{"format", 1}, {"varied", {Tripod()}}, {"paper", {a}}})), "my.json"));
}

TEST(GraspTableValidation, FileLevelMistakes) {
  std::string msg = ErrorOf("{\"format\": 1,\n  \"varied\": [ {\"name\": \"TP\",, } ]\n}");
  EXPECT_HAS(msg, "grasp table my.json: not valid JSON at line 2, column 29");
  msg = ErrorOf("");
  EXPECT_HAS(msg, "grasp table my.json: not valid JSON at line 1");
  msg = ErrorOf("[1, 2]");
  EXPECT_HAS(msg, "grasp table my.json: expected a JSON object, got array");
  msg = ErrorOf(DumpJson(json({{"varied", {Tripod()}}})));
  EXPECT_HAS(msg, "field \"format\": missing");
  msg = ErrorOf(DumpJson(json({{"format", 2}, {"varied", {Tripod()}}})));
  EXPECT_HAS(msg, "field \"format\": expected 1, got 2");
  msg = ErrorOf(DumpJson(json({{"format", 1}, {"varied", {Tripod()}}, {"classes", 1}})));
  EXPECT_HAS(msg, "unknown top-level field \"classes\"");
  msg = ErrorOf(DumpJson(json({{"format", 1}})));
  EXPECT_HAS(msg, "no classes");
  msg = ErrorOf(DumpJson(json({{"format", 1}, {"varied", Tripod()}})));
  EXPECT_HAS(msg, "field \"varied\": expected an array of classes, got object");
  msg = ErrorOf(DumpJson(json({{"format", 1}, {"paper", {1}}})));
  EXPECT_HAS(msg, "grasp table my.json: class (paper entry 0): expected an object, got number");
}

TEST(GraspTableValidation, MissingFileNamesIt) {
  const auto path = test_support::TestTempDir() / "no-such-table.json";
  std::filesystem::remove(path);
  for (auto load : {+[](const std::filesystem::path& p) { ReadGraspTableFile(p); },
                    +[](const std::filesystem::path& p) { LoadGraspTable(p); }}) {
    try {
      load(path);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_HAS(msg, "grasp table '" + path.string() + "' does not exist");
    }
  }
}

}  // namespace
}  // namespace grasptune
