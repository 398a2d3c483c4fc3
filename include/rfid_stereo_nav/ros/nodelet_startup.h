// What every nodelet does when its configuration is bad: say why, and refuse to start.
#pragma once

#include <ros/node_handle.h>

#include <string>

namespace rfid_stereo_nav
{

/// Logs @p why as FATAL under the nodelet's @p name and throws core::ConfigError, which makes
/// the nodelet manager refuse to load it ("Failed to load nodelet").
[[noreturn]] void failStartup(const std::string& name, const std::string& why);

/// The private string parameter @p key, or failStartup() naming it and saying @p what it is.
std::string requireStringParam(const ros::NodeHandle& pnh, const std::string& name,
                               const std::string& key, const std::string& what);

}  // namespace rfid_stereo_nav
