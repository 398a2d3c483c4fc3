// The shipped tag registry loads; bad registry files fail naming the file and the entry; the
// YAML form of a description reads back to the same description.
#include "rfid_stereo_nav/core/drivers/tag_registry.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

using rfid_stereo_nav::test::writeTemp;

std::string loadError(const std::string& path)
{
  return rfid_stereo_nav::test::configErrorOf([&] { loadTagRegistry(path); });
}

// A registry file with one entry "0A1B" made of @p body (indented description lines).
std::string registryWith(const std::string& name, const std::string& body)
{
  return writeTemp(name, "tags:\n  \"0A1B\":\n" + body);
}

const std::string kChairBody = "    kind: obstacle\n    object_class: chair\n";

}  // namespace

TEST(TagRegistry, TheShippedRegistryLoads)
{
  const std::string path = std::string(RSN_SOURCE_DIR) + "/maps/tag_registry.yaml";
  TagRegistry registry;
  ASSERT_NO_THROW(registry = loadTagRegistry(path));
  ASSERT_EQ(registry.size(), 3u);

  // Values as written in maps/tag_registry.yaml.
  const TagDescription* wall = registry.find("00A1B2C3D4E50001");
  ASSERT_NE(wall, nullptr);
  EXPECT_EQ(wall->kind, TagKind::kLandmark);
  EXPECT_EQ(wall->object_class, ObjectClass::kWallLandmark);
  EXPECT_EQ(wall->node_id, 1);
  EXPECT_EQ(wall->node_index, 1);
  EXPECT_DOUBLE_EQ(wall->world_x_m, 2.0);
  EXPECT_DOUBLE_EQ(wall->world_y_m, 1.165);
  EXPECT_EQ(wall->label, "node 1 left wall");

  const TagDescription* chair = registry.find("00a1b2c3d4e50102");
  ASSERT_NE(chair, nullptr);
  EXPECT_EQ(chair->object_class, ObjectClass::kChair);
  EXPECT_EQ(chair->hue_max, 10);
  EXPECT_DOUBLE_EQ(chair->radius_m, 0.336);

  const TagDescription* badge = registry.find("00A1B2C3D4E50203");
  ASSERT_NE(badge, nullptr);
  EXPECT_EQ(badge->kind, TagKind::kPerson);
  EXPECT_EQ(badge->hue_max, 179);  // default
  EXPECT_DOUBLE_EQ(badge->height_m, 1.70);

  // Every entry would fit on a tag and read back.
  for (const auto& [id, d] : registry.entries()) {
    const auto memory = encodeTagMemory(d);
    TagDescription back;
    EXPECT_EQ(decodeTagMemory({memory.begin(), memory.end()}, back), TagMemoryStatus::kOk) << id;
    EXPECT_EQ(back.label, d.label) << id;
  }
}

TEST(TagRegistry, LookupIsCaseInsensitiveAndMissesAreNull)
{
  TagRegistry r;
  TagDescription d;
  d.label = "x";
  r.add("ab01", d);
  ASSERT_NE(r.find("AB01"), nullptr);
  EXPECT_EQ(r.find("ab01")->label, "x");
  EXPECT_EQ(r.entries().count("AB01"), 1u);
  EXPECT_EQ(r.find("AB02"), nullptr);
  EXPECT_EQ(r.find("not hex"), nullptr);
  EXPECT_THROW(r.add("AB01", d), std::invalid_argument);
  EXPECT_THROW(r.add("XYZ", d), std::invalid_argument);
}

TEST(TagRegistry, BadEntriesNameTheFileAndTheEntry)
{
  struct Case
  {
    std::string body, expect_key, expect_text;
  };
  const std::vector<Case> cases = {
      {kChairBody + "    radius_sm: 0.3\n", "'tags.0A1B.radius_sm'", "typo"},
      {"    kind: furniture\n    object_class: chair\n", "'tags.0A1B.kind'", "landmark"},
      {"    kind: obstacle\n", "'tags.0A1B.object_class'", "missing"},
      {kChairBody + "    hue_max: 200\n", "'tags.0A1B.hue_max'", "179"},
      {kChairBody + "    sat_min: 1.5\n", "'tags.0A1B.sat_min'", "type"},
      {kChairBody + "    radius_m: -0.1\n", "'tags.0A1B.radius_m'", "65.535"},
      {kChairBody + "    height_m: .nan\n", "'tags.0A1B.height_m'", "65.535"},
      {kChairBody + "    world_x_m: 3.0e9\n", "'tags.0A1B.world_x_m'", "coordinate"},
      {kChairBody + "    label: \"" + std::string(38, 'x') + "\"\n", "'tags.0A1B.label'", "37"},
      {kChairBody + "    label: \"caf\xC3\xA9\"\n", "'tags.0A1B.label'", "ASCII"},
      {kChairBody + "    node_index: 2\n", "'tags.0A1B.node_index'", "landmark"},
      {"    kind: landmark\n    object_class: wall_landmark\n", "'tags.0A1B.node_index'", "1-4"},
      {"    kind: landmark\n    object_class: wall_landmark\n    node_index: 5\n",
       "'tags.0A1B.node_index'", "[0, 4]"},
      {kChairBody + "    marker_id: 587\n", "'tags.0A1B.marker_id'", "586"},
      {kChairBody + "    marker_id: -2\n", "'tags.0A1B.marker_id'", "586"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path =
        registryWith("bad_entry_" + std::to_string(i) + ".yaml", cases[i].body);
    const std::string e = loadError(path);
    EXPECT_NE(e.find(path), std::string::npos) << i << ": " << e;
    EXPECT_NE(e.find(cases[i].expect_key), std::string::npos) << i << ": " << e;
    EXPECT_NE(e.find(cases[i].expect_text), std::string::npos) << i << ": " << e;
  }
}

TEST(TagRegistry, BadIdsAndBadStructureAreNamed)
{
  const std::string bad_id = writeTemp("bad_id.yaml", "tags:\n  XYZ:\n" + kChairBody);
  std::string e = loadError(bad_id);
  EXPECT_NE(e.find(bad_id), std::string::npos) << e;
  EXPECT_NE(e.find("'tags.XYZ'"), std::string::npos) << e;

  const std::string twice =
      writeTemp("twice.yaml", "tags:\n  \"0a1b\":\n" + kChairBody + "  \"0A1B\":\n" + kChairBody);
  e = loadError(twice);
  EXPECT_NE(e.find("'tags.0A1B'"), std::string::npos) << e;
  EXPECT_NE(e.find("already"), std::string::npos) << e;

  const std::string not_map = writeTemp("not_map.yaml", "tags:\n  \"0A1B\": 5\n");
  e = loadError(not_map);
  EXPECT_NE(e.find("'tags.0A1B' must be a mapping"), std::string::npos) << e;

  const std::string no_tags = writeTemp("no_tags.yaml", "tagz:\n  \"0A1B\":\n" + kChairBody);
  e = loadError(no_tags);
  EXPECT_NE(e.find(no_tags), std::string::npos) << e;
  EXPECT_NE(e.find("'tags' is missing"), std::string::npos) << e;

  const std::string extra = writeTemp("extra.yaml", "tags: {}\nversion: 2\n");
  e = loadError(extra);
  EXPECT_NE(e.find("'version'"), std::string::npos) << e;

  const std::string syntax = writeTemp("syntax.yaml", "tags: [\n");
  e = loadError(syntax);
  EXPECT_NE(e.find(syntax), std::string::npos) << e;
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;

  const std::string missing = testing::TempDir() + "/no_such_registry.yaml";
  e = loadError(missing);
  EXPECT_NE(e.find(missing), std::string::npos) << e;

  EXPECT_EQ(loadTagRegistry(writeTemp("empty.yaml", "tags: {}\n")).size(), 0u);
}

TEST(TagRegistry, TheYamlFormReadsBackToTheSameDescription)
{
  TagDescription d;
  d.kind = TagKind::kLandmark;
  d.object_class = ObjectClass::kDoor;
  d.hue_min = 170;
  d.hue_max = 8;
  d.sat_min = 255;
  d.val_min = 7;
  d.footprint_length_m = 0.9;
  d.footprint_width_m = 0.045;
  d.radius_m = 0.451;
  d.height_m = 2.1;
  d.world_x_m = -12.345;
  d.world_y_m = 0.001;
  d.world_z_m = 1.5;
  d.node_id = 42;
  d.node_index = 4;
  d.label = "null";  // a word YAML would read as nothing if it were not quoted

  const std::string text = tagDescriptionToYaml(d);
  const YamlParams p(YAML::Load(text), "roundtrip.yaml");
  const TagDescription back = readTagDescription(p);
  EXPECT_EQ(encodeTagMemory(back), encodeTagMemory(d)) << text;
  EXPECT_EQ(back.label, "null");
  EXPECT_NE(text.find("world_x_m: -12.345"), std::string::npos) << text;
  EXPECT_NE(text.find("kind: landmark"), std::string::npos) << text;
  EXPECT_EQ(text.find("marker_id"), std::string::npos) << "no print, no key: " << text;

  d.marker_id = 53;
  const std::string with_marker = tagDescriptionToYaml(d);
  const TagDescription back_marker =
      readTagDescription(YamlParams(YAML::Load(with_marker), "roundtrip.yaml"));
  EXPECT_EQ(back_marker.marker_id, 53) << with_marker;
  EXPECT_EQ(encodeTagMemory(back_marker), encodeTagMemory(d)) << with_marker;
}
