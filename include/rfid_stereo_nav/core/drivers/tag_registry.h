// The tag registry (maps/tag_registry.yaml): descriptions of tags whose memory is blank or
// unreadable, by tag id; and the YAML form of a TagDescription shared with the tag_memory tool.
#pragma once

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <cstddef>
#include <map>
#include <string>

namespace rfid_stereo_nav::core
{

/**
 * Reads one TagDescription from the mapping @p p: keys kind and object_class (by name, as
 * toString() spells them: "landmark", "chair", ...) are required; hue_min, hue_max (0-179),
 * sat_min, val_min (0-255), footprint_length_m, footprint_width_m, radius_m, height_m
 * (0-65.535 m), world_x_m, world_y_m, world_z_m [m, map frame], node_id (0-255),
 * node_index (1-4 for landmarks, 0 otherwise), marker_id (-1 none, or the printed AprilTag
 * 36h11 marker 0-586) and label (at most 37 printable ASCII
 * characters) are optional with TagDescription's defaults. Unknown keys are errors
 * (p.finish()). The result always encodes with encodeTagMemory(). Throws ConfigError
 * "<file>: key '<prefix><key>' <reason>".
 */
TagDescription readTagDescription(const YamlParams& p);

/// @p description as a YAML block mapping (one "key: value" line each, metres to the
/// millimetre) that readTagDescription() reads back.
std::string tagDescriptionToYaml(const TagDescription& description);

/// Tag id -> description, for tags that carry no usable memory.
class TagRegistry
{
 public:
  /// Adds @p tag_id (hex, either case; stored upper-case). Throws std::invalid_argument for an
  /// id that is not hex or is already present.
  void add(const std::string& tag_id, const TagDescription& description);
  /// The description of @p tag_id (hex, either case), or null when it is not registered.
  const TagDescription* find(const std::string& tag_id) const;
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  /// All entries by upper-case tag id.
  const std::map<std::string, TagDescription>& entries() const { return entries_; }

 private:
  std::map<std::string, TagDescription> entries_;
};

/**
 * Loads a registry file: a top-level mapping `tags:` of tag id (hex, as the reader reports it,
 * case-insensitive) to a description mapping (readTagDescription()). Throws ConfigError naming
 * the file and the entry ("tags.<id>" or "tags.<id>.<key>").
 */
TagRegistry loadTagRegistry(const std::string& path);

}  // namespace rfid_stereo_nav::core
