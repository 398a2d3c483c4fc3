// Small helpers shared by the unit tests.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace rfid_stereo_nav::test
{

/// Writes @p text to a file @p name in the test's temporary folder; returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// The message of the ConfigError that @p f throws, or "" when it throws none.
template <class F>
std::string configErrorOf(F&& f)
{
  try {
    f();
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Expects Params::validate() to throw a ConfigError naming @p field once @p spoil has changed
/// the defaults: a check that throws for another field, or not at all, fails.
template <class Params, class Spoil>
void expectRejected(const std::string& field, Spoil&& spoil)
{
  Params p;
  spoil(p);
  const std::string error = configErrorOf([&p] { p.validate(); });
  EXPECT_NE(error.find(field), std::string::npos)
      << "spoiling " << field << ", validate() said \"" << error << "\"";
}

/// A drive with round numbers: wheel radius 0.1 m, separation 0.5 m, gear 10, 1000 counts/rev.
inline core::DiffDriveParams roundDrive()
{
  core::DiffDriveParams p;
  p.wheel_radius_m = 0.1;
  p.wheel_separation_m = 0.5;
  p.gear_ratio = 10.0;
  p.encoder_counts_per_rev = 1000;
  return p;
}

}  // namespace rfid_stereo_nav::test
