// The world as triangles to render, at a given time (people walk): walls, floor, ceiling,
// chairs and tables from boxes, people from boxes and a low-poly head, landmark tags as small
// patterned squares on the walls.
#pragma once

#include "rfid_stereo_nav/core/sim/world.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace rfid_stereo_nav::core
{

/// How a surface looks: a procedural texture, or a plain colour with fine noise.
enum class Material : std::uint8_t
{
  kPlaster,
  kBrick,
  kWood,
  kTiles,
  kGlass,
  kCeiling,
  kFabric,  ///< objects and clothes: colour + noise
  kSkin,
  kTag,  ///< a landmark tag's binary pattern, or its printed AprilTag marker
};

struct Triangle
{
  Eigen::Vector3f a, b, c;  ///< map frame [m]
  Eigen::Vector3f normal;   ///< unit, map frame
  Material material = Material::kPlaster;
  /// kFabric / kSkin: base colour (BGR, 0-255). kTag: the 16-bit pattern in r (as an int).
  Eigen::Vector3f colour{200, 200, 200};
  /// kTag: the square's corner and its two unit edge directions (pattern coordinates).
  Eigen::Vector3f origin{0, 0, 0}, u_axis{1, 0, 0}, v_axis{0, 0, 1};
  float size_m = 0.0f;
  /// kTag: the AprilTag 36h11 marker printed on the square (10 x 10 cells: a white quiet zone
  /// of one cell around the 8 x 8 marker), or -1 for the 4 x 4 pattern of the tag id.
  int marker_id = -1;
  /// Which object it belongs to (index into Scene::objects; -1 for the building).
  int object = -1;
};

/// What an object is, for ground truth and pictures.
struct SceneObject
{
  std::string id;
  std::string tag_id;
  ObjectClass object_class = ObjectClass::kUnknown;
};

struct Scene
{
  std::vector<Triangle> triangles;
  std::vector<SceneObject> objects;
};

/// The triangles of @p world at @p time_s [s] (ceiling at the highest wall's top).
Scene buildScene(const World& world, double time_s);

/// Side of a landmark tag's printed square [m], and its 4 x 4 pattern from the tag id (tags
/// without a printed marker).
constexpr float kTagSquareM = 0.15f;
/// Cells across the printed square of a marker tag: quiet zone, border, 6 data bits, ...
constexpr int kMarkerSquareCells = 10;
std::uint16_t tagPattern(const std::string& tag_id);

}  // namespace rfid_stereo_nav::core
