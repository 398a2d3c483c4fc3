// The project's 72-byte tag memory layout (docs/tag_memory.md): what a tag says about the
// object it is attached to.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

constexpr std::size_t kTagMemoryBytes = 72;
constexpr std::uint8_t kTagMemoryMagic = 0xA5;
constexpr std::uint8_t kTagMemoryVersion = 1;
/// Highest printed-marker id a tag can name: the AprilTag 36h11 dictionary has 587 markers.
constexpr int kMaxMarkerId = 586;

enum class TagKind : std::uint8_t
{
  kUnknown = 0,
  kLandmark = 1,
  kObstacle = 2,
  kPerson = 3,
};

enum class ObjectClass : std::uint8_t
{
  kUnknown = 0,
  kChair = 1,
  kTable = 2,
  kPerson = 3,
  kBox = 4,
  kWallLandmark = 5,
  kDoor = 6,
};

const char* toString(TagKind kind);
const char* toString(ObjectClass object_class);

/// What a tag's memory describes. Units: millimetres on the tag, metres here.
struct TagDescription
{
  TagKind kind = TagKind::kUnknown;
  ObjectClass object_class = ObjectClass::kUnknown;
  /// Colour as an OpenCV HSV box: hue 0-179, saturation and value 0-255.
  std::uint8_t hue_min = 0, hue_max = 179, sat_min = 0, val_min = 0;
  double footprint_length_m = 0.0;  ///< along the object's own x axis [m]
  double footprint_width_m = 0.0;   ///< [m]
  double radius_m = 0.0;            ///< circumscribed radius r of the footprint [m]
  double height_m = 0.0;            ///< [m]
  /// Landmark tags: position of the tag in the map frame [m]; node and index 1-4 in the node.
  double world_x_m = 0.0, world_y_m = 0.0, world_z_m = 0.0;
  std::uint8_t node_id = 0;
  std::uint8_t node_index = 0;
  /// Id of the printed AprilTag 36h11 marker beside the tag (0-586), -1 for none.
  int marker_id = -1;
  /// Free text, at most 37 ASCII characters ("red chair").
  std::string label;

  /// Half the footprint's narrower side [m]: the object's centre is never nearer a wall than
  /// this, whichever way it stands; 0 without a footprint.
  double halfNarrowerSideM() const { return 0.5 * std::min(footprint_length_m, footprint_width_m); }
};

enum class TagMemoryStatus
{
  kOk,
  kBlank,        ///< all bytes 0x00 or all 0xFF: never written
  kWrongSize,    ///< not 72 bytes
  kBadMagic,     ///< not this project's layout
  kBadVersion,   ///< a layout version this code does not know
  kBadChecksum,  ///< CRC mismatch: corrupted
  kBadField,     ///< a field out of range (e.g. unknown kind)
};

const char* toString(TagMemoryStatus status);

/// Encodes @p description into the 72-byte layout with its CRC. Throws std::invalid_argument
/// for values that do not fit (negative sizes, label too long, coordinates beyond +-2147 km,
/// marker id outside -1..586).
std::array<std::uint8_t, kTagMemoryBytes> encodeTagMemory(const TagDescription& description);

/// Decodes @p bytes; on any status but kOk, @p description is left unchanged.
TagMemoryStatus decodeTagMemory(const std::vector<std::uint8_t>& bytes,
                                TagDescription& description);

}  // namespace rfid_stereo_nav::core
