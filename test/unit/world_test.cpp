// World files: the shipped ones load with the paper's geometry; broken ones fail naming the
// file and the entry.
#include "rfid_stereo_nav/core/sim/world.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kMaps = std::string(RSN_SOURCE_DIR) + "/maps/";

std::string errorOf(const std::string& text)
{
  const std::string path = rfid_stereo_nav::test::writeTemp("broken.world.yaml", text);
  return rfid_stereo_nav::test::configErrorOf([&] { loadWorld(path); });
}

/// A valid small world, to break one entry at a time.
const std::string kBase =
    "name: t\n"
    "walls:\n"
    "  - {from: [0, 1], to: [5, 1]}\n"
    "  - {from: [0, -1], to: [5, -1]}\n"
    "nodes:\n"
    "  - {id: A, number: 1}\n"
    "landmarks:\n"
    "  - {tag_id: \"0101\", x_m: 1.0, y_m: 1.0, node: A, index: 1}\n"
    "  - {tag_id: \"0102\", x_m: 2.0, y_m: 1.0, node: A, index: 2}\n"
    "  - {tag_id: \"0103\", x_m: 1.0, y_m: -1.0, node: A, index: 3}\n"
    "  - {tag_id: \"0104\", x_m: 2.0, y_m: -1.0, node: A, index: 4}\n";

}  // namespace

TEST(World, TheCorridorIsThePapers)
{
  const World w = loadWorld(kMaps + "corridor.world.yaml");
  EXPECT_EQ(w.name, "corridor");
  ASSERT_EQ(w.nodes.size(), 6u);
  EXPECT_EQ(w.landmarks.size(), 24u);
  // Passage 233 cm wide: the two long walls.
  EXPECT_NEAR(w.walls[0].from.y_m - w.walls[2].from.y_m, 2.33, 1e-9);
  // Node A: the centre of its four tags, on the corridor's centre line.
  const WorldNode* a = w.node("A");
  ASSERT_NE(a, nullptr);
  EXPECT_NEAR(a->y_m, 0.0, 1e-9);
  // Tags 1 and 2 of a node 117 cm apart; tag 1 on the left wall faces the corridor (-y).
  const WorldLandmarkTag* t1 = nullptr;
  const WorldLandmarkTag* t2 = nullptr;
  for (const WorldLandmarkTag& l : w.landmarks) {
    if (l.node == "A" && l.index == 1) t1 = &l;
    if (l.node == "A" && l.index == 2) t2 = &l;
  }
  ASSERT_TRUE(t1 && t2);
  EXPECT_NEAR(std::hypot(t2->x_m - t1->x_m, t2->y_m - t1->y_m), 1.17, 1e-6);
  EXPECT_NEAR(t1->facing_rad, -M_PI / 2, 1e-9);
  EXPECT_FALSE(w.obstacles.empty());
  ASSERT_EQ(w.people.size(), 2u);
  EXPECT_EQ(w.people[0].path.size(), 2u);
  EXPECT_EQ(w.people[1].path.size(), 1u);
}

TEST(World, EveryTagCarriesItsDescription)
{
  const World w = loadWorld(kMaps + "corridor.world.yaml");
  const auto memories = w.tagMemories();
  EXPECT_EQ(memories.size(), w.landmarks.size() + w.obstacles.size() + w.people.size());
  for (const auto& [id, bytes] : memories) {
    TagDescription d;
    ASSERT_EQ(decodeTagMemory(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), d),
              TagMemoryStatus::kOk)
        << id;
    if (d.kind == TagKind::kLandmark) {
      // A landmark's memory holds its own position (the paper's method).
      bool found = false;
      for (const WorldLandmarkTag& l : w.landmarks) {
        if (l.tag_id != id) continue;
        found = true;
        EXPECT_NEAR(d.world_x_m, l.x_m, 1e-3);
        EXPECT_NEAR(d.world_y_m, l.y_m, 1e-3);
        EXPECT_EQ(d.node_index, l.index);
        EXPECT_EQ(d.marker_id, l.marker_id);
      }
      EXPECT_TRUE(found) << id;
    }
  }
}

TEST(World, CorridorLandmarksCarryTheirPrintedMarker)
{
  const World w = loadWorld(kMaps + "corridor.world.yaml");
  for (const WorldLandmarkTag& l : w.landmarks) {
    const WorldNode* n = w.node(l.node);
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(l.marker_id, n->number * 10 + l.index) << l.tag_id;
  }
}

TEST(World, MarkerIdsOutOfRangeOrTwiceAreRefused)
{
  auto withMarker = [](std::string text, const std::string& entry, const std::string& marker) {
    text.replace(text.find(entry), entry.size(), entry.substr(0, entry.size() - 1) +
                                                     ", marker_id: " + marker + "}");
    return text;
  };
  const std::string ok = withMarker(kBase, "index: 1}", "0");
  EXPECT_EQ(errorOf(withMarker(ok, "index: 2}", "586")), "");
  const std::string e_range = errorOf(withMarker(kBase, "index: 3}", "587"));
  EXPECT_NE(e_range.find("'landmarks[2].marker_id'"), std::string::npos) << e_range;
  const std::string e_negative = errorOf(withMarker(kBase, "index: 1}", "-1"));
  EXPECT_NE(e_negative.find("'landmarks[0].marker_id'"), std::string::npos) << e_negative;
  const std::string e_twice = errorOf(withMarker(ok, "index: 4}", "0"));
  EXPECT_NE(e_twice.find("'landmarks[3].marker_id'"), std::string::npos) << e_twice;
  EXPECT_NE(e_twice.find("used twice"), std::string::npos) << e_twice;
}

TEST(World, TheOfficeLoads)
{
  const World w = loadWorld(kMaps + "office.world.yaml");
  EXPECT_EQ(w.nodes.size(), 1u);
  EXPECT_EQ(w.obstacles.size(), 3u);
}

TEST(World, BrokenFilesNameTheFileAndTheEntry)
{
  EXPECT_EQ(errorOf(kBase), "");
  auto expectError = [](const std::string& text, const std::string& entry) {
    const std::string e = errorOf(text);
    EXPECT_NE(e.find("broken.world.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(entry), std::string::npos) << "expected '" << entry << "' in: " << e;
  };
  expectError(kBase + "  - {tag_id: \"0105\", x_m: 3.0, y_m: 1.0, node: G, index: 1}\n",
              "'landmarks[4].node'");
  expectError(kBase + "  - {tag_id: \"0101\", x_m: 3.0, y_m: 1.0, node: A, index: 1}\n",
              "'landmarks[4].tag_id'");
  expectError(kBase + "  - {tag_id: \"0106\", x_m: 3.0, y_m: 0.0, node: A, index: 2}\n",
              "'landmarks[4].");
  expectError(kBase +
                  "obstacles:\n  - {id: c, tag_id: \"02\", x_m: 2, y_m: 0.98,"
                  " description: {kind: obstacle, object_class: chair, radius_m: 0.3}}\n",
              "'obstacles[0].x_m'");
  expectError(kBase + "people:\n  - {id: p, tag_id: \"03\", path: [1, 0, 3, 0]}\n",
              "'people[0].speed_mps'");
  expectError(kBase + "colour: red\n", "'colour'");
  expectError(kBase + "decoys:\n  - {id: d, kind: statue, x_m: 2, y_m: 0}\n", "'decoys[0].kind'");
  expectError(kBase + "decoys:\n  - {id: d, kind: boxes, x_m: 2, y_m: 0, height_m: 3.0}\n",
              "'decoys[0].height_m'");
  expectError(kBase + "people:\n  - {id: p, tag_id: \"03\", path: [1, 0], width_scale: 2}\n",
              "'people[0].width_scale'");
  std::string no_tag4 = kBase.substr(0, kBase.rfind("  - {tag_id"));
  expectError(no_tag4, "node 'A' needs exactly");
  std::string bad_texture = kBase;
  bad_texture.replace(bad_texture.find("to: [5, 1]}"), 11, "to: [5, 1], texture: marble}");
  expectError(bad_texture, "'walls[0].texture'");
}

TEST(World, DecoysAndStandingPeopleLoad)
{
  const std::string path = rfid_stereo_nav::test::writeTemp(
      "decoys.world.yaml",
      kBase +
          "people:\n  - {id: p, tag_id: \"03\", path: [1, 0], facing_rad: 1.5, width_scale: 0.9}\n"
          "decoys:\n  - {id: coat, kind: coat_rack, x_m: 2, y_m: 0.2, height_m: 1.8, hue: 40}\n"
          "  - {id: print, kind: poster, x_m: 3, y_m: 1.0, yaw_rad: -1.57}\n");
  const World w = loadWorld(path);
  ASSERT_EQ(w.decoys.size(), 2u);
  EXPECT_EQ(w.decoys[0].kind, DecoyKind::kCoatRack);
  EXPECT_DOUBLE_EQ(w.decoys[0].height_m, 1.8);
  EXPECT_EQ(w.decoys[0].hue, 40);
  EXPECT_EQ(w.decoys[1].kind, DecoyKind::kPoster);
  EXPECT_STREQ(toString(w.decoys[1].kind), "poster");
  // A standing person faces the way the file says.
  ASSERT_EQ(w.people.size(), 1u);
  EXPECT_DOUBLE_EQ(personHeading(w.people[0], 3.0), 1.5);
  EXPECT_DOUBLE_EQ(w.people[0].width_scale, 0.9);
}
