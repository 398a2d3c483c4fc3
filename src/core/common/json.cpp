#include "rfid_stereo_nav/core/common/json.h"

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

}  // namespace rfid_stereo_nav::core
