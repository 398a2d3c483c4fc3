// The tools' JSON: escaping, and the one-line objects they print last, which scripts parse.
#include "rfid_stereo_nav/core/common/json.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

TEST(Json, EscapesQuotesBackslashesAndControlCharacters)
{
  EXPECT_EQ(jsonEscape("a\"b\\c\n"), "a\\\"b\\\\c\\u000a");
  EXPECT_EQ(jsonEscape("plain"), "plain");
}

TEST(JsonObject, KeepsTheOrderAndWritesNonFiniteNumbersAsNull)
{
  JsonObject j;
  j.add("rate", 0.95).add("count", 3).add("name", "F \"end\"").add("nan", std::nan(""));
  j.add("inf", INFINITY);
  EXPECT_EQ(j.str(),
            "{\"rate\": 0.95, \"count\": 3, \"name\": \"F \\\"end\\\"\", \"nan\": null, "
            "\"inf\": null}");
  EXPECT_EQ(JsonObject().str(), "{}");
}
