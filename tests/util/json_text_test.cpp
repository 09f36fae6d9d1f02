#include "util/json_text.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace grasptune {
namespace {

TEST(JsonText, RoundTripsAndIndentsAsNlohmannJson) {
  const nlohmann::json j = {{"rms", {0.1, 1e-300, -2.5}}, {"name", "Gr\u00fcn"}, {"n", 7}, {"ok", true}};
  EXPECT_EQ(DumpJson(j), j.dump());
  EXPECT_EQ(DumpJson(j, 2), j.dump(2));
  EXPECT_NE(DumpJson(j, 2), DumpJson(j));
  EXPECT_EQ(ParseJson(DumpJson(j)), j);
  EXPECT_EQ(ParseJson(DumpJson(j, 1)), j);
}

TEST(JsonText, BadTextAndBadStringsThrowNlohmannJsonsErrors) {
  try {
    ParseJson("{\"a\": [1, 2,, 3]}");
    FAIL() << "no error";
  } catch (const nlohmann::json::parse_error& e) {
    EXPECT_EQ(e.byte, 13u);
  }
  EXPECT_THROW(ParseJson(""), nlohmann::json::parse_error);
  EXPECT_THROW(DumpJson(nlohmann::json(std::string("\xff"))), nlohmann::json::type_error);
}

}  // namespace
}  // namespace grasptune
