#include "rfid_stereo_nav/core/common/json.h"

#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav::core
{

std::string jsonEscape(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

JsonObject& JsonObject::add(const std::string& key, double value)
{
  char buf[32];
  if (std::isfinite(value)) {
    // %.6g keeps six significant digits: enough for every figure the tools report.
    std::snprintf(buf, sizeof(buf), "%.6g", value);
  } else {
    std::snprintf(buf, sizeof(buf), "null");
  }
  fields_.emplace_back(key, buf);
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, int value)
{
  fields_.emplace_back(key, std::to_string(value));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value)
{
  fields_.emplace_back(key, "\"" + jsonEscape(value) + "\"");
  return *this;
}

std::string JsonObject::str() const
{
  std::string out = "{";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    if (i > 0) out += ", ";
    out += "\"" + jsonEscape(fields_[i].first) + "\": " + fields_[i].second;
  }
  return out + "}";
}

}  // namespace rfid_stereo_nav::core
