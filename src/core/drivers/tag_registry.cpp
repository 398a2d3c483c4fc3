#include "rfid_stereo_nav/core/drivers/tag_registry.h"

#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

constexpr std::size_t kMaxLabelChars = 37;

template <class Enum>
std::string knownNames(int last)
{
  std::string out;
  for (int v = 0; v <= last; ++v) {
    out += (out.empty() ? "" : ", ") + std::string(toString(static_cast<Enum>(v)));
  }
  return out;
}

// toString() is the one spelling of the names; parsing inverts it so the two never drift.
template <class Enum>
Enum readEnum(const YamlParams& p, const std::string& key, int last, const char* what)
{
  std::string name;
  p.require(key, name);
  for (int v = 0; v <= last; ++v) {
    if (name == toString(static_cast<Enum>(v))) return static_cast<Enum>(v);
  }
  p.fail(key, "is '" + name + "', not a " + what + " (known: " + knownNames<Enum>(last) + ")");
}

std::uint8_t readByte(const YamlParams& p, const std::string& key, int max, std::uint8_t value)
{
  // Read as int: yaml-cpp would read a one-character scalar into a char type as the character.
  int v = value;
  if (p.get(key, v) && (v < 0 || v > max)) {
    p.fail(key, "must be an integer in [0, " + std::to_string(max) + "]");
  }
  return static_cast<std::uint8_t>(v);
}

double readSize(const YamlParams& p, const std::string& key)
{
  double v = 0.0;
  // The same rounding as encodeTagMemory, so what passes here always encodes.
  if (p.get(key, v) && !(std::round(v * 1000.0) >= 0.0 && std::round(v * 1000.0) <= 65535.0)) {
    p.fail(key, "must be in [0, 65.535] m");
  }
  return v;
}

double readCoordinate(const YamlParams& p, const std::string& key)
{
  double v = 0.0;
  const double limit_mm = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  if (p.get(key, v) && !(std::abs(std::round(v * 1000.0)) <= limit_mm)) {
    p.fail(key, "must be a finite coordinate within +-2147483.647 m");
  }
  return v;
}

std::string millimetres(double metres)
{
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.3f", metres);
  return buffer;
}

}  // namespace

TagDescription readTagDescription(const YamlParams& p)
{
  TagDescription d;
  d.kind = readEnum<TagKind>(p, "kind", static_cast<int>(TagKind::kPerson), "tag kind");
  d.object_class = readEnum<ObjectClass>(p, "object_class", static_cast<int>(ObjectClass::kDoor),
                                         "object class");
  d.hue_min = readByte(p, "hue_min", 179, d.hue_min);
  d.hue_max = readByte(p, "hue_max", 179, d.hue_max);
  d.sat_min = readByte(p, "sat_min", 255, d.sat_min);
  d.val_min = readByte(p, "val_min", 255, d.val_min);
  d.footprint_length_m = readSize(p, "footprint_length_m");
  d.footprint_width_m = readSize(p, "footprint_width_m");
  d.radius_m = readSize(p, "radius_m");
  d.height_m = readSize(p, "height_m");
  d.world_x_m = readCoordinate(p, "world_x_m");
  d.world_y_m = readCoordinate(p, "world_y_m");
  d.world_z_m = readCoordinate(p, "world_z_m");
  d.node_id = readByte(p, "node_id", 255, d.node_id);
  d.node_index = readByte(p, "node_index", 4, d.node_index);
  if (d.kind == TagKind::kLandmark && d.node_index == 0) {
    p.fail("node_index", "must be 1-4 for a landmark tag (its place in its node)");
  }
  if (d.kind != TagKind::kLandmark && d.node_index != 0) {
    p.fail("node_index", "must be 0 (or absent) unless the tag is a landmark");
  }
  if (p.get("marker_id", d.marker_id) && (d.marker_id < -1 || d.marker_id > kMaxMarkerId)) {
    p.fail("marker_id", "must be -1 (no printed marker) or an AprilTag 36h11 id in [0, 586]");
  }
  if (p.get("label", d.label)) {
    if (d.label.size() > kMaxLabelChars) {
      p.fail("label", "is longer than " + std::to_string(kMaxLabelChars) + " characters");
    }
    for (char c : d.label) {
      // decodeTagMemory refuses anything else, so it must not be written.
      if (c < 0x20 || c > 0x7E) p.fail("label", "must be printable ASCII");
    }
  }
  p.finish();
  try {
    encodeTagMemory(d);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(p.file() + ": " + e.what());
  }
  return d;
}

std::string tagDescriptionToYaml(const TagDescription& d)
{
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << toString(d.kind);
  out << YAML::Key << "object_class" << YAML::Value << toString(d.object_class);
  out << YAML::Key << "hue_min" << YAML::Value << static_cast<int>(d.hue_min);
  out << YAML::Key << "hue_max" << YAML::Value << static_cast<int>(d.hue_max);
  out << YAML::Key << "sat_min" << YAML::Value << static_cast<int>(d.sat_min);
  out << YAML::Key << "val_min" << YAML::Value << static_cast<int>(d.val_min);
  out << YAML::Key << "footprint_length_m" << YAML::Value << millimetres(d.footprint_length_m);
  out << YAML::Key << "footprint_width_m" << YAML::Value << millimetres(d.footprint_width_m);
  out << YAML::Key << "radius_m" << YAML::Value << millimetres(d.radius_m);
  out << YAML::Key << "height_m" << YAML::Value << millimetres(d.height_m);
  out << YAML::Key << "world_x_m" << YAML::Value << millimetres(d.world_x_m);
  out << YAML::Key << "world_y_m" << YAML::Value << millimetres(d.world_y_m);
  out << YAML::Key << "world_z_m" << YAML::Value << millimetres(d.world_z_m);
  out << YAML::Key << "node_id" << YAML::Value << static_cast<int>(d.node_id);
  out << YAML::Key << "node_index" << YAML::Value << static_cast<int>(d.node_index);
  // Only when there is one: descriptions without a print keep their earlier text.
  if (d.marker_id >= 0) out << YAML::Key << "marker_id" << YAML::Value << d.marker_id;
  out << YAML::Key << "label" << YAML::Value << YAML::DoubleQuoted << d.label;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void TagRegistry::add(const std::string& tag_id, const TagDescription& description)
{
  std::vector<std::uint8_t> bytes;
  if (!tagIdFromHex(tag_id, bytes) || bytes.empty() || bytes.size() > kRfidMaxTagIdBytes) {
    throw std::invalid_argument("tag id '" + tag_id + "' is not 1-" +
                                std::to_string(kRfidMaxTagIdBytes) + " bytes of hex");
  }
  const std::string id = tagIdToHex(bytes.data(), bytes.size());
  if (!entries_.emplace(id, description).second) {
    throw std::invalid_argument("tag id '" + tag_id + "' is registered twice (as " + id + ")");
  }
}

const TagDescription* TagRegistry::find(const std::string& tag_id) const
{
  std::vector<std::uint8_t> bytes;
  if (!tagIdFromHex(tag_id, bytes)) return nullptr;
  const auto it = entries_.find(tagIdToHex(bytes.data(), bytes.size()));
  return it == entries_.end() ? nullptr : &it->second;
}

TagRegistry loadTagRegistry(const std::string& path)
{
  // Parsed here rather than with YamlParams::loadFile because the entries are keyed by tag id,
  // so the keys must be iterated; the error messages are the same.
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(path + ": the top level must be a mapping of keys");
  const YamlParams top(root, path);
  const YamlParams tags = top.child("tags");
  top.finish();

  TagRegistry registry;
  for (const auto& kv : root["tags"]) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(path + ": key 'tags' has an entry whose tag id is not a plain value");
    }
    const std::string id = kv.first.Scalar();
    const YamlParams entry = tags.child(id);
    std::vector<std::uint8_t> bytes;
    if (!tagIdFromHex(id, bytes) || bytes.empty() || bytes.size() > kRfidMaxTagIdBytes) {
      tags.fail(id, "is not a tag id (1-" + std::to_string(kRfidMaxTagIdBytes) +
                        " bytes of hex, as the reader reports it)");
    }
    const TagDescription d = readTagDescription(entry);
    try {
      registry.add(id, d);
    } catch (const std::invalid_argument&) {
      tags.fail(id, "repeats a tag id already registered (ids are case-insensitive)");
    }
  }
  return registry;
}

}  // namespace rfid_stereo_nav::core
