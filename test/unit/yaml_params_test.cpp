#include "rfid_stereo_nav/core/common/yaml_params.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <fstream>

using rfid_stereo_nav::core::ConfigError;
using rfid_stereo_nav::core::YamlParams;

namespace
{

YamlParams fromText(const std::string& text)
{
  return YamlParams(YAML::Load(text), "/cfg/test.yaml");
}

std::string errorOf(const std::function<void()>& f)
{
  return rfid_stereo_nav::test::configErrorOf(f);
}

}  // namespace

TEST(YamlParams, OptionalKeysKeepDefaults)
{
  const YamlParams p = fromText("a_m: 2.5");
  double a = 1.0, b = 7.0;
  EXPECT_TRUE(p.get("a_m", a));
  EXPECT_FALSE(p.get("b_m", b));
  EXPECT_DOUBLE_EQ(a, 2.5);
  EXPECT_DOUBLE_EQ(b, 7.0);
}

TEST(YamlParams, WrongTypeNamesFileAndKey)
{
  const YamlParams p = fromText("cell_size_m: four");
  double v = 0.0;
  const std::string e = errorOf([&] { p.get("cell_size_m", v); });
  EXPECT_NE(e.find("/cfg/test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'cell_size_m'"), std::string::npos) << e;
}

TEST(YamlParams, MissingRequiredKeyIsAnError)
{
  const YamlParams p = fromText("x: 1");
  int v = 0;
  EXPECT_NE(errorOf([&] { p.require("needed", v); }).find("'needed' is missing"),
            std::string::npos);
}

TEST(YamlParams, UnknownKeysAreReportedByFinish)
{
  const YamlParams p = fromText("known: 1\ntypo_keyy: 2");
  int v = 0;
  p.get("known", v);
  const std::string e = errorOf([&] { p.finish(); });
  EXPECT_NE(e.find("'typo_keyy'"), std::string::npos) << e;
}

TEST(YamlParams, NestedKeysCarryTheirPath)
{
  const YamlParams p = fromText("posterior:\n  cell_size_m: [1]\nlist:\n  - {a: x}");
  double v = 0.0;
  const std::string e = errorOf([&] { p.child("posterior").get("cell_size_m", v); });
  EXPECT_NE(e.find("'posterior.cell_size_m'"), std::string::npos) << e;
  const std::vector<YamlParams> items = p.childList("list");
  ASSERT_EQ(items.size(), 1u);
  const std::string e2 = errorOf([&] { items[0].get("a", v); });
  EXPECT_NE(e2.find("'list[0].a'"), std::string::npos) << e2;
}

TEST(YamlParams, MissingAndMalformedFilesAreNamed)
{
  EXPECT_NE(
      errorOf([] { YamlParams::loadFile("/nonexistent/x.yaml"); }).find("/nonexistent/x.yaml"),
      std::string::npos);
  const std::string path = testing::TempDir() + "/broken.yaml";
  std::ofstream(path) << "a: [1, 2\n";
  EXPECT_NE(errorOf([&] { YamlParams::loadFile(path); }).find("not valid YAML"), std::string::npos);
}

TEST(YamlParams, RelativePathsResolveAgainstTheFile)
{
  const YamlParams p = fromText("a: 1");
  EXPECT_EQ(p.resolvePath("model.yaml"), "/cfg/model.yaml");
  EXPECT_EQ(p.resolvePath("/abs/model.yaml"), "/abs/model.yaml");
}
