// The fixed-buffer JSON writer: valid JSON (read back by nlohmann::json),
// commas and nesting right, overflow reported instead of truncated output.
#include "runtime/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace navd::runtime {
namespace {

TEST(JsonWriter, NestedObjectsAndArraysReadBack) {
  char buf[256];
  JsonWriter w(buf, sizeof buf);
  w.begin_object().string("a", "x").integer("n", -42).begin_array("list");
  w.number(nullptr, 1.25, 2).string(nullptr, "y").begin_object().boolean("b", true).end_object();
  w.end_array().begin_object("o").null("z").number("inf", INFINITY, 3).end_object().end_object();
  ASSERT_TRUE(w.ok());
  EXPECT_STREQ(buf, R"({"a":"x","n":-42,"list":[1.25,"y",{"b":true}],"o":{"z":null,"inf":null}})");
  const auto j = nlohmann::json::parse(buf);
  EXPECT_EQ(j["list"][2]["b"], true);
}

TEST(JsonWriter, NumbersRoundToTheirDecimalsWithoutNegativeZero) {
  char buf[64];
  JsonWriter w(buf, sizeof buf);
  w.begin_object().number("a", -0.0004, 3).number("b", 2.0006, 3).number("c", 12.5, 0).end_object();
  EXPECT_STREQ(buf, R"({"a":0.000,"b":2.001,"c":13})");
}

TEST(JsonWriter, OverflowAndUnbalancedNestingAreNotOk) {
  char buf[16];
  JsonWriter w(buf, sizeof buf);
  w.begin_object().string("key", "a value too long for it").end_object();
  EXPECT_FALSE(w.ok());
  EXPECT_LT(w.size(), sizeof buf);
  char big[64];
  JsonWriter open(big, sizeof big);
  open.begin_object().begin_array("x");
  EXPECT_FALSE(open.ok());
  JsonWriter extra(big, sizeof big);
  extra.end_object();
  EXPECT_FALSE(extra.ok());
}

TEST(JsonWriter, NestingDeeperThanItsLimitIsNotOk) {
  char buf[256];
  JsonWriter w(buf, sizeof buf);
  for (int i = 0; i < JsonWriter::kMaxDepth; ++i) w.begin_array(nullptr);
  for (int i = 0; i < JsonWriter::kMaxDepth; ++i) w.end_array();
  EXPECT_TRUE(w.ok()) << buf;
  JsonWriter deep(buf, sizeof buf);
  // One level too many: the writer cannot track it, so even the closes that
  // balance what it tracked leave it not ok.
  for (int i = 0; i <= JsonWriter::kMaxDepth; ++i) deep.begin_array(nullptr);
  for (int i = 0; i < JsonWriter::kMaxDepth; ++i) deep.end_array();
  EXPECT_FALSE(deep.ok()) << buf;
}

TEST(JsonWriter, ControlCharactersAreEscaped) {
  char buf[64];
  JsonWriter w(buf, sizeof buf);
  w.begin_object().string("s", "a\tb\x01").end_object();
  ASSERT_TRUE(w.ok());
  EXPECT_STREQ(buf, R"({"s":"a\u0009b\u0001"})");
  EXPECT_EQ(nlohmann::json::parse(buf)["s"], "a\tb\x01");
}

}  // namespace
}  // namespace navd::runtime
