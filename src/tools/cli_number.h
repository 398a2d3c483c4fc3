// A command-line number, for the tools' argument parsing: the whole of the value, finite, or
// the tool's usage message with the reason (which exits).
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

namespace rfid_stereo_nav::tools
{

/// The number @p value of @p flag; anything else calls @p usage ([[noreturn]]) with the reason.
template <class Usage>
double cliNumber(const std::string& flag, const std::string& value, Usage usage)
{
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(v))
    usage(flag + " needs a number, got '" + value + "'");
  return v;
}

}  // namespace rfid_stereo_nav::tools
