#include "json.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <limits>

namespace moorsim::cli {
namespace {

TEST(JsonWriter, EscapesStrings) {
  EXPECT_EQ(JsonWriter::quote("plain"), "\"plain\"");
  EXPECT_EQ(JsonWriter::quote("a \"b\" \\ c"), R"("a \"b\" \\ c")");
  EXPECT_EQ(JsonWriter::quote("tab\tnew\nret\r"), R"("tab\tnew\nret\r")");
  EXPECT_EQ(JsonWriter::quote(std::string_view("\x01\x1f\x7f", 3)), R"("\u0001\u001f\u007f")");
  EXPECT_EQ(JsonWriter::quote(std::string_view("nul\0", 4)), R"("nul\u0000")");
}

TEST(JsonWriter, KeepsUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(JsonWriter::quote("m\xcb\x86"
                              "3 \xe2\x82\xac \xf0\x9f\x8c\x8a"),
            "\"m\xcb\x86"
            "3 \xe2\x82\xac \xf0\x9f\x8c\x8a\"");
  EXPECT_EQ(JsonWriter::quote("bad \xff byte"), R"("bad \ufffd byte")");
  EXPECT_EQ(JsonWriter::quote("cut \xe2\x82"), R"("cut \ufffd\ufffd")");
  EXPECT_EQ(JsonWriter::quote("overlong \xc0\xaf"), R"("overlong \ufffd\ufffd")");
  EXPECT_EQ(JsonWriter::quote("surrogate \xed\xa0\x80"), R"("surrogate \ufffd\ufffd\ufffd")");
}

TEST(JsonWriter, WritesNumbersExactly) {
  EXPECT_EQ(JsonWriter::number(0.1), "0.10000000000000001");
  EXPECT_EQ(JsonWriter::number(-535727.991818), "-535727.99181799998");
  EXPECT_EQ(JsonWriter::number(1e300), "1.0000000000000001e+300");
  EXPECT_EQ(JsonWriter::number(-0.0), "0");
  EXPECT_EQ(JsonWriter::number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(JsonWriter::number(-std::numeric_limits<double>::infinity()), "null");
  for (const double x : {911089.456952, 1.0 / 3.0, 6.02214076e23, 4.9e-324}) {
    EXPECT_EQ(std::strtod(JsonWriter::number(x).c_str(), nullptr), x) << x;
  }
}

TEST(JsonWriter, LaysOutNestedValues) {
  JsonWriter json;
  const std::array<double, 3> v = {1.0, -2.5, std::numeric_limits<double>::infinity()};
  json.begin_object();
  json.key("ok").value(true);
  json.key("n").value(3);
  json.key("s").value("x");
  json.key("v").array(v);
  json.key("rows").begin_array();
  json.array(v);
  json.end_array();
  json.key("empty").begin_object().end_object();
  json.key("none").begin_array().end_array();
  json.key("z").null();
  json.end_object();
  EXPECT_EQ(json.str(),
            "{\n"
            "  \"ok\": true,\n"
            "  \"n\": 3,\n"
            "  \"s\": \"x\",\n"
            "  \"v\": [1, -2.5, null],\n"
            "  \"rows\": [\n"
            "    [1, -2.5, null]\n"
            "  ],\n"
            "  \"empty\": {},\n"
            "  \"none\": [],\n"
            "  \"z\": null\n"
            "}");
}

}  // namespace
}  // namespace moorsim::cli
