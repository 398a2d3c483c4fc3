// The little JSON the command-line tools print.
#pragma once

#include <string>

namespace rfid_stereo_nav::core
{

/// @p text with '"', '\\' and control characters escaped, for use inside a JSON string.
std::string jsonEscape(const std::string& text);

}  // namespace rfid_stereo_nav::core
