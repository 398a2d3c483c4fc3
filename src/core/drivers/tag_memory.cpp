#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include "rfid_stereo_nav/core/common/crc16.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

// Byte offsets of the layout; docs/tag_memory.md is the reference.
constexpr std::size_t kMagic = 0, kVersion = 1, kKind = 2, kClass = 3, kHueMin = 4, kHueMax = 5,
                      kSatMin = 6, kValMin = 7, kLength = 8, kWidth = 10, kRadius = 12,
                      kHeight = 14, kWorldX = 16, kWorldY = 20, kWorldZ = 24, kNode = 28,
                      kNodeIndex = 29, kMarker = 30, kLabel = 32, kLabelBytes = 38, kCrc = 70;

void putU16(std::array<std::uint8_t, kTagMemoryBytes>& b, std::size_t at, std::uint16_t v)
{
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

void putI32(std::array<std::uint8_t, kTagMemoryBytes>& b, std::size_t at, std::int32_t v)
{
  const auto u = static_cast<std::uint32_t>(v);
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(u >> (8 * i));
}

std::uint16_t getU16(const std::vector<std::uint8_t>& b, std::size_t at)
{
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

std::int32_t getI32(const std::vector<std::uint8_t>& b, std::size_t at)
{
  std::uint32_t u = 0;
  for (std::size_t i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(b[at + i]) << (8 * i);
  return static_cast<std::int32_t>(u);
}

std::uint16_t millimetresU16(double metres, const char* field)
{
  const double mm = std::round(metres * 1000.0);
  if (!(mm >= 0.0 && mm <= 65535.0)) {
    throw std::invalid_argument(std::string("tag memory: ") + field + " must be in [0, 65.535] m");
  }
  return static_cast<std::uint16_t>(mm);
}

std::int32_t millimetresI32(double metres, const char* field)
{
  const double mm = std::round(metres * 1000.0);
  if (!(std::abs(mm) <= static_cast<double>(std::numeric_limits<std::int32_t>::max()))) {
    throw std::invalid_argument(std::string("tag memory: ") + field + " out of range");
  }
  return static_cast<std::int32_t>(mm);
}

}  // namespace

const char* toString(TagKind kind)
{
  switch (kind) {
    case TagKind::kLandmark:
      return "landmark";
    case TagKind::kObstacle:
      return "obstacle";
    case TagKind::kPerson:
      return "person";
    case TagKind::kUnknown:
      break;
  }
  return "unknown";
}

const char* toString(ObjectClass object_class)
{
  switch (object_class) {
    case ObjectClass::kChair:
      return "chair";
    case ObjectClass::kTable:
      return "table";
    case ObjectClass::kPerson:
      return "person";
    case ObjectClass::kBox:
      return "box";
    case ObjectClass::kWallLandmark:
      return "wall_landmark";
    case ObjectClass::kDoor:
      return "door";
    case ObjectClass::kUnknown:
      break;
  }
  return "unknown";
}

const char* toString(TagMemoryStatus status)
{
  switch (status) {
    case TagMemoryStatus::kOk:
      return "ok";
    case TagMemoryStatus::kBlank:
      return "blank";
    case TagMemoryStatus::kWrongSize:
      return "wrong size";
    case TagMemoryStatus::kBadMagic:
      return "not this project's layout";
    case TagMemoryStatus::kBadVersion:
      return "unknown layout version";
    case TagMemoryStatus::kBadChecksum:
      return "checksum mismatch";
    case TagMemoryStatus::kBadField:
      return "field out of range";
  }
  return "?";
}

std::array<std::uint8_t, kTagMemoryBytes> encodeTagMemory(const TagDescription& d)
{
  if (d.label.size() >= kLabelBytes) {
    throw std::invalid_argument("tag memory: label longer than 37 characters");
  }
  if (d.hue_min > 179 || d.hue_max > 179) {
    throw std::invalid_argument("tag memory: hue must be in [0, 179]");
  }
  if (d.marker_id < -1 || d.marker_id > kMaxMarkerId) {
    throw std::invalid_argument("tag memory: marker_id " + std::to_string(d.marker_id) +
                                " must be -1 (none) or in [0, 586]");
  }
  std::array<std::uint8_t, kTagMemoryBytes> b{};
  b[kMagic] = kTagMemoryMagic;
  b[kVersion] = kTagMemoryVersion;
  b[kKind] = static_cast<std::uint8_t>(d.kind);
  b[kClass] = static_cast<std::uint8_t>(d.object_class);
  b[kHueMin] = d.hue_min;
  b[kHueMax] = d.hue_max;
  b[kSatMin] = d.sat_min;
  b[kValMin] = d.val_min;
  putU16(b, kLength, millimetresU16(d.footprint_length_m, "footprint_length_m"));
  putU16(b, kWidth, millimetresU16(d.footprint_width_m, "footprint_width_m"));
  putU16(b, kRadius, millimetresU16(d.radius_m, "radius_m"));
  putU16(b, kHeight, millimetresU16(d.height_m, "height_m"));
  putI32(b, kWorldX, millimetresI32(d.world_x_m, "world_x_m"));
  putI32(b, kWorldY, millimetresI32(d.world_y_m, "world_y_m"));
  putI32(b, kWorldZ, millimetresI32(d.world_z_m, "world_z_m"));
  b[kNode] = d.node_id;
  b[kNodeIndex] = d.node_index;
  // Stored as id + 1 so that 0, what every older tag holds, means "no printed marker".
  putU16(b, kMarker, static_cast<std::uint16_t>(d.marker_id + 1));
  std::copy(d.label.begin(), d.label.end(), b.begin() + kLabel);
  const std::uint16_t crc = crc16Xmodem(b.data(), kCrc);
  putU16(b, kCrc, crc);
  return b;
}

TagMemoryStatus decodeTagMemory(const std::vector<std::uint8_t>& b, TagDescription& out)
{
  if (b.size() != kTagMemoryBytes) return TagMemoryStatus::kWrongSize;
  if (std::all_of(b.begin(), b.end(), [](std::uint8_t v) { return v == 0x00; }) ||
      std::all_of(b.begin(), b.end(), [](std::uint8_t v) { return v == 0xFF; })) {
    return TagMemoryStatus::kBlank;
  }
  if (b[kMagic] != kTagMemoryMagic) return TagMemoryStatus::kBadMagic;
  if (b[kVersion] != kTagMemoryVersion) return TagMemoryStatus::kBadVersion;
  if (crc16Xmodem(b.data(), kCrc) != getU16(b, kCrc)) return TagMemoryStatus::kBadChecksum;
  if (b[kKind] > static_cast<std::uint8_t>(TagKind::kPerson) ||
      b[kClass] > static_cast<std::uint8_t>(ObjectClass::kDoor) || b[kHueMin] > 179 ||
      b[kHueMax] > 179 || b[kNodeIndex] > 4 || getU16(b, kMarker) > kMaxMarkerId + 1 ||
      getI32(b, kWorldX) == std::numeric_limits<std::int32_t>::min() ||
      getI32(b, kWorldY) == std::numeric_limits<std::int32_t>::min() ||
      getI32(b, kWorldZ) == std::numeric_limits<std::int32_t>::min()) {
    return TagMemoryStatus::kBadField;
  }
  TagDescription d;
  d.kind = static_cast<TagKind>(b[kKind]);
  d.object_class = static_cast<ObjectClass>(b[kClass]);
  d.hue_min = b[kHueMin];
  d.hue_max = b[kHueMax];
  d.sat_min = b[kSatMin];
  d.val_min = b[kValMin];
  d.footprint_length_m = getU16(b, kLength) / 1000.0;
  d.footprint_width_m = getU16(b, kWidth) / 1000.0;
  d.radius_m = getU16(b, kRadius) / 1000.0;
  d.height_m = getU16(b, kHeight) / 1000.0;
  d.world_x_m = getI32(b, kWorldX) / 1000.0;
  d.world_y_m = getI32(b, kWorldY) / 1000.0;
  d.world_z_m = getI32(b, kWorldZ) / 1000.0;
  d.node_id = b[kNode];
  d.node_index = b[kNodeIndex];
  d.marker_id = static_cast<int>(getU16(b, kMarker)) - 1;
  const auto label_begin = b.begin() + kLabel;
  const auto label_end = std::find(label_begin, label_begin + kLabelBytes, 0);
  // Only the one canonical encoding decodes: the label NUL-terminated and NUL-padded.
  if (label_end == label_begin + kLabelBytes ||
      !std::all_of(label_end, label_begin + kLabelBytes, [](std::uint8_t v) { return v == 0; })) {
    return TagMemoryStatus::kBadField;
  }
  d.label.assign(label_begin, label_end);
  if (!std::all_of(d.label.begin(), d.label.end(), [](char c) { return c >= 0x20 && c < 0x7F; })) {
    return TagMemoryStatus::kBadField;
  }
  out = d;
  return TagMemoryStatus::kOk;
}

}  // namespace rfid_stereo_nav::core
