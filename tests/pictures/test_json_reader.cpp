// The JSON reader on RFC 8259 examples and on malformed text.
#include "cases/pictures/json_reader.hpp"

#include <gtest/gtest.h>

namespace rw::pictures {
namespace {

TEST(JsonReader, ReadsNestedValuesByPath) {
  const JsonValue v = parse_json(R"({"P1_kN": 152.25, "force": {"min_kN": -1e-3, "lost": false},
    "list": [1, "a\u00e9\n", null, {"k": true}], "empty": {}, "none": null, "name": "w\"x"})",
                                 "t.json");
  EXPECT_EQ(*v.at_path("P1_kN")->number(), 152.25);
  EXPECT_EQ(*v.at_path("force.min_kN")->number(), -1e-3);
  EXPECT_TRUE(std::get<bool>(v.at_path("force.lost")->v) == false);
  EXPECT_TRUE(v.at_path("none")->is_null());
  EXPECT_EQ(std::get<std::string>(v.at_path("name")->v), "w\"x");
  const auto& list = *std::get<std::shared_ptr<JsonArray>>(v.at_path("list")->v);
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(std::get<std::string>(list[1].v), "a\xc3\xa9\n");  // U+00E9 as UTF-8
  EXPECT_EQ(v.at_path("force.max_kN"), nullptr);
  EXPECT_EQ(v.at_path("P1_kN.x"), nullptr);  // not an object
  EXPECT_NE(v.at_path("empty")->object(), nullptr);
}

TEST(JsonReader, MalformedTextNamesTheLine) {
  const auto error = [](const char* text) {
    try {
      parse_json(text, "s.json");
    } catch (const JsonError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("{\n\"a\": 1,\n\"b\" 2}"), "s.json:3: expected ':'");
  EXPECT_EQ(error("{\"a\": tru}"), "s.json:1: unexpected character 't' (expected a value)");
  EXPECT_EQ(error("[1, 2"), "s.json:1: expected ']'");
  EXPECT_EQ(error("\"abc"), "s.json:1: unterminated string");
  EXPECT_EQ(error("{} x"), "s.json:1: unexpected text after the JSON value");
}

}  // namespace
}  // namespace rw::pictures
