// Every shipped YAML file loads; bad files fail naming the file and the key.
#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/rfid_reader_config.h"
#include "rfid_stereo_nav/core/localization/landmark_localizer_config.h"
#include "rfid_stereo_nav/core/perception/near_field_config.h"
#include "rfid_stereo_nav/core/perception/perception_config.h"
#include "rfid_stereo_nav/core/perception/person_detector.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/core/rfid/tracker_config.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/simulator_config.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

std::vector<std::string> yamlFiles(const std::string& dir)
{
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml")
        out.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  return out;
}

using rfid_stereo_nav::test::writeTemp;

std::string loadError(const std::string& path)
{
  return rfid_stereo_nav::test::configErrorOf([&] { loadTagLocalizerConfig(path); });
}

}  // namespace

TEST(ConfigFiles, EveryShippedConfigLoads)
{
  const std::vector<std::string> files = yamlFiles(std::string(RSN_SOURCE_DIR) + "/launch/config");
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    const std::string name = f.substr(f.rfind('/') + 1);
    if (name.rfind("tag_localizer", 0) == 0) {
      TagLocalizerConfig c;
      ASSERT_NO_THROW(c = loadTagLocalizerConfig(f)) << f;
      EXPECT_FALSE(c.antennas.empty()) << f;
      for (const AntennaConfig& a : c.antennas) EXPECT_NE(a.model, nullptr) << f;
    } else if (name.rfind("sensor_model", 0) == 0) {
      EXPECT_NO_THROW(loadSensorModel(f)) << f;
    } else if (name == "base_driver.yaml") {
      BaseDriverConfig c;
      ASSERT_NO_THROW(c = loadBaseDriverConfig(f)) << f;
      EXPECT_EQ(c.controller.drive.encoder_counts_per_rev, 2000) << "500 lines x 4 edges";
    } else if (name == "perception.yaml") {
      PerceptionConfig c;
      ASSERT_NO_THROW(c = loadPerceptionConfig(f)) << f;
      EXPECT_EQ(c.map_frame, "map") << f;
    } else if (name == "rfid_reader.yaml") {
      EXPECT_NO_THROW(loadRfidReaderConfig(f)) << f;
    } else if (name == "simulator.yaml") {
      SimulatorConfig c;
      ASSERT_NO_THROW(c = loadSimulatorConfig(f)) << f;
      EXPECT_NO_THROW(loadWorld(c.world_file)) << c.world_file;
      // The simulated amplifiers speak what the driver expects, of the wheels it believes in.
      const BaseDriverConfig driver = loadBaseDriverConfig(c.base_driver_config_file);
      EXPECT_EQ(c.robot.amplifier.protocol.encoder_counter_param,
                driver.left.amplifier.protocol.encoder_counter_param);
      EXPECT_EQ(c.robot.base.nominal.gear_ratio, driver.controller.drive.gear_ratio);
      EXPECT_EQ(c.robot.reader.fitted_antennas.size(), c.antennas.size());
    } else if (name == "navigator.yaml") {
      NavigatorConfig c;
      ASSERT_NO_THROW(c = loadNavigatorConfig(f)) << f;
      // The avoidance keeps clear of the disc the simulator and the evaluation measure.
      const SimulatorConfig sim =
          loadSimulatorConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/simulator.yaml");
      EXPECT_DOUBLE_EQ(c.planner.robot_radius_m, sim.robot.robot_radius_m) << f;
      // The command guard rolls commands out under the ramps of the base that runs them.
      const BaseDriverConfig base =
          loadBaseDriverConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/base_driver.yaml");
      EXPECT_DOUBLE_EQ(c.command_guard.linear_accel_mps2,
                       base.controller.drive.max_linear_accel_mps2)
          << f;
      EXPECT_DOUBLE_EQ(c.command_guard.angular_accel_radps2,
                       base.controller.drive.max_angular_accel_radps2)
          << f;
      // A person tag read is looked for on the side of the antenna the tracker knows it by.
      const TagLocalizerConfig tags =
          loadTagLocalizerConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/tag_localizer.yaml");
      ASSERT_EQ(c.antenna_frames.size(), tags.antennas.size()) << f;
      for (const AntennaConfig& a : tags.antennas) {
        ASSERT_LT(static_cast<std::size_t>(a.id), c.antenna_frames.size()) << f;
        EXPECT_EQ(c.antenna_frames[static_cast<std::size_t>(a.id)], a.frame) << f;
      }
    } else if (name == "landmark_localizer.yaml") {
      LandmarkLocalizerConfig c;
      ASSERT_NO_THROW(c = loadLandmarkLocalizerConfig(f)) << f;
      // The printed markers are the renderer's: 8 of the 10 cells of the tag square.
      EXPECT_NEAR(c.localizer.markers.marker_size_m, 0.8 * kTagSquareM, 1e-6) << f;
    } else if (name == "near_field.yaml") {
      NearFieldConfig c;
      ASSERT_NO_THROW(c = loadNearFieldConfig(f)) << f;
      // The band covers the disc the avoidance keeps clear.
      const NavigatorConfig nav =
          loadNavigatorConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/navigator.yaml");
      EXPECT_GE(c.near_field.half_width_m, nav.planner.robot_radius_m) << f;
      // Nearer than its disparity search reaches, the near field reads that nearest depth: the
      // navigator must stop there already, or it would drive on into what is nearer still.
      const SimulatorConfig sim =
          loadSimulatorConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/simulator.yaml");
      const double nearest_ahead_m =
          CameraMount{}.x_m + sim.camera.model.fx() / c.near_field.downscale *
                                  sim.camera.model.baseline_m / c.near_field.num_disparities;
      EXPECT_LE(nearest_ahead_m - nav.planner.robot_radius_m, nav.near_field.stop_gap_m) << f;
    } else if (name == "person_model.yaml") {
      PersonModel m;
      ASSERT_NO_THROW(m = loadPersonModel(f)) << f;
      EXPECT_GE(m.samples, 100) << "trained on too few people: " << f;
    } else {
      ADD_FAILURE() << f << ": no loader test knows this file; add one here";
    }
  }
}

TEST(ConfigFiles, EveryRvizViewIsValidYaml)
{
  // rviz silently falls back to an empty window on a file it cannot parse.
  const std::string dir = std::string(RSN_SOURCE_DIR) + "/rviz";
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".rviz")
        files.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    YAML::Node root;
    ASSERT_NO_THROW(root = YAML::LoadFile(f)) << f;
    ASSERT_TRUE(root["Visualization Manager"]["Displays"].IsSequence()) << f;
    EXPECT_EQ(root["Visualization Manager"]["Global Options"]["Fixed Frame"].as<std::string>(),
              "map")
        << f;
  }
}

TEST(ConfigFiles, ATypoNamesTheFileAndTheKey)
{
  const std::string model = writeTemp("m.yaml", "type: simplified\n");
  const std::string path = writeTemp("typo.yaml",
                                     "antennas:\n  - {id: 0, frame: a, sensor_model_file: m.yaml}\n"
                                     "posterior:\n  cell_sise_m: 0.04\n");
  const std::string e = loadError(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("'posterior.cell_sise_m'"), std::string::npos) << e;
  (void)model;
}

TEST(ConfigFiles, BadValuesAndReferencesAreNamed)
{
  writeTemp("m.yaml", "type: simplified\n");
  const std::string head = "antennas:\n  - {id: 0, frame: a, sensor_model_file: m.yaml}\n";
  EXPECT_NE(
      loadError(writeTemp("c1.yaml", head + "estimate_point: median\n")).find("'estimate_point'"),
      std::string::npos);
  EXPECT_NE(
      loadError(writeTemp("c2.yaml", head + "publish_rate_hz: 0\n")).find("'publish_rate_hz'"),
      std::string::npos);
  EXPECT_NE(loadError(writeTemp("c3.yaml", head + "max_tracked_tags: 0\n")).find("c3.yaml"),
            std::string::npos);
  const std::string missing_model = loadError(
      writeTemp("c4.yaml", "antennas:\n  - {id: 0, frame: a, sensor_model_file: no.yaml}\n"));
  EXPECT_NE(missing_model.find("no.yaml"), std::string::npos) << missing_model;
  const std::string twice =
      loadError(writeTemp("c5.yaml",
                          "antennas:\n  - {id: 0, frame: a, sensor_model_file: m.yaml}\n"
                          "  - {id: 0, frame: b, sensor_model_file: m.yaml}\n"));
  EXPECT_NE(twice.find("'antennas[1].id'"), std::string::npos) << twice;
  EXPECT_NE(loadError(writeTemp("c6.yaml", "map_frame: map\n")).find("'antennas'"),
            std::string::npos);
}

TEST(ConfigFiles, SimulatorErrorsNameTheFileAndTheKey)
{
  const std::string dir = std::string(RSN_SOURCE_DIR) + "/launch/config/";
  const std::string head = "world_file: " + dir + "../../maps/corridor.world.yaml\n" +
                           "base_driver_config_file: " + dir + "base_driver.yaml\n" +
                           "antennas: [{id: 0, frame: a}]\n";
  auto error = [](const std::string& path) {
    return rfid_stereo_nav::test::configErrorOf([&] { loadSimulatorConfig(path); });
  };
  EXPECT_EQ(error(writeTemp("s0.yaml", head)), "");
  const std::string typo = error(writeTemp("s1.yaml", head + "camera: {rate_hz: 10, widht: 3}\n"));
  EXPECT_NE(typo.find("s1.yaml"), std::string::npos) << typo;
  EXPECT_NE(typo.find("widht"), std::string::npos) << typo;
  EXPECT_NE(error(writeTemp("s2.yaml", head + "real_time_factor: -1\n")).find("'real_time_factor'"),
            std::string::npos);
  EXPECT_NE(error(writeTemp("s3.yaml", head + "base: {slip_correlation_s: 0}\n"))
                .find("slip_correlation_s"),
            std::string::npos);
  EXPECT_NE(error(writeTemp("s4.yaml", "base_driver_config_file: x\nantennas: []\n"))
                .find("'world_file'"),
            std::string::npos);
}
