#include "rfid_stereo_nav/ros/nodelet_startup.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <ros/console.h>

namespace rfid_stereo_nav
{

void failStartup(const std::string& name, const std::string& why)
{
  ROS_FATAL_NAMED(name, "%s", why.c_str());
  throw core::ConfigError(why);
}

std::string requireStringParam(const ros::NodeHandle& pnh, const std::string& name,
                               const std::string& key, const std::string& what)
{
  std::string value;
  if (!pnh.getParam(key, value) || value.empty()) {
    failStartup(name, "parameter " + pnh.resolveName(key) + " is not set: " + what);
  }
  return value;
}

}  // namespace rfid_stereo_nav
