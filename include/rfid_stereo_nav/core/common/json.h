// The little JSON the command-line tools print.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rfid_stereo_nav::core
{

/// @p text with '"', '\\' and control characters escaped, for use inside a JSON string.
std::string jsonEscape(const std::string& text);

/// One flat JSON object, keys in the order added: what a tool prints as its last line.
class JsonObject
{
 public:
  /// A number; NaN and infinities become null (JSON has no such numbers).
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, int value);
  JsonObject& add(const std::string& key, const std::string& value);
  /// {"key": value, ...} on one line.
  std::string str() const;

 private:
  std::vector<std::pair<std::string, std::string>> fields_;  // key, value as JSON text
};

}  // namespace rfid_stereo_nav::core
