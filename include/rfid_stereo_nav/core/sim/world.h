// A simulated world (maps/*.world.yaml; every key: docs/simulator.md): walls, landmark nodes
// with their four wall tags, tagged obstacles and people, decoys. Map frame [m, rad]. Loaded
// with errors that name the file and the entry.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct Point2
{
  double x_m = 0.0, y_m = 0.0;
};

/// A vertical wall between two floor points (map frame) [m].
struct WorldWall
{
  Point2 from, to;
  double height_m = 2.5;
  std::string texture = "plaster";  ///< plaster | brick | wood | tiles | glass
};

/// A landmark tag on a wall: its position is written in its memory (the paper's method).
struct WorldLandmarkTag
{
  std::string tag_id;  ///< hex, as the reader reports it
  double x_m = 0.0, y_m = 0.0, z_m = 1.2;
  std::string node;         ///< id of the node it belongs to
  int index = 1;            ///< 1-4 within the node (the paper's tags 1-2 and 3-4)
  double facing_rad = 0.0;  ///< normal of its wall, towards the free space (derived on load)
  /// Printed AprilTag 36h11 marker beside the tag (0-586, unique), -1 for none; written into
  /// the tag's memory and drawn by the renderer.
  int marker_id = -1;
  /// The way the print faces [rad, map]. NaN: flat on the wall (facing_rad). Otherwise it is
  /// a blade sign on a bracket across the wall, centred on the tag's position (up to 15 cm
  /// from the wall; why: docs/simulator.md, world files).
  double marker_facing_rad = std::numeric_limits<double>::quiet_NaN();
};

/// A landmark node: four wall tags; its position is the centre of the four (the paper's).
struct WorldNode
{
  std::string id;               ///< e.g. "A"
  int number = 0;               ///< 0-99, the number used in the topological edge code
  double x_m = 0.0, y_m = 0.0;  ///< centre of its tags (derived on load)
};

/// A tagged object standing on the floor.
struct WorldObstacle
{
  std::string id;
  std::string tag_id;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  /// Class, colour, footprint, radius r and height; written to the tag's memory.
  TagDescription description;
};

/// A tagged person, standing (one path point) or walking along a path, back and forth.
struct WorldPerson
{
  std::string id;
  std::string tag_id;
  std::vector<Point2> path;
  double speed_mps = 0.0;
  double height_m = 1.7;
  std::uint8_t shirt_hue = 110;  ///< OpenCV hue 0-179 of the clothes
  /// A standing person (one path point) faces this way [rad, map]; walkers face their way.
  double facing_rad = 0.0;
  /// Build: the widths of shoulders, arms and legs scaled by this (0.7-1.3).
  double width_scale = 1.0;
  TagDescription description;  ///< kind person, class person
  /// Where the person is now when the simulation moves them itself (walkers who give way to
  /// the robot, core/sim/giving_way_walkers.h), overriding the path: personPosition and
  /// personHeading return it. Unset, the person walks their path whatever stands on it.
  struct Placement
  {
    Point2 at;                 ///< [m, map]
    double heading_rad = 0.0;  ///< the way they face [rad, map]
  };
  std::optional<Placement> placed;
};

/// Things without a tag that a people detector may mistake for a person (they are rendered
/// and labelled, never read by the reader).
enum class DecoyKind : std::uint8_t
{
  kPoster,    ///< a printed figure on a wall: flat, at the wall's depth
  kCoatRack,  ///< a pole with a coat hanging from it, about a person's height
  kBoxes,     ///< a stack of cardboard boxes
};

struct WorldDecoy
{
  std::string id;
  DecoyKind kind = DecoyKind::kBoxes;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  ///< posters: the wall point and its normal
  double height_m = 1.6;                       ///< top above the floor [m]
  std::uint8_t hue = 20;                       ///< OpenCV hue of the coat or print
};

const char* toString(DecoyKind kind);

struct World
{
  std::string name;
  std::string file;  ///< where it was loaded from
  std::vector<WorldWall> walls;
  std::string floor_texture = "tiles";
  /// Where the robot starts (map frame) [m, rad].
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  std::vector<WorldNode> nodes;
  std::vector<WorldLandmarkTag> landmarks;
  std::vector<WorldObstacle> obstacles;
  std::vector<WorldPerson> people;
  std::vector<WorldDecoy> decoys;

  /// The node with @p id, or null.
  const WorldNode* node(const std::string& id) const;
  /// The 72 memory bytes every tag of the world carries (landmarks: their position).
  std::vector<std::pair<std::string, std::array<std::uint8_t, kTagMemoryBytes>>> tagMemories()
      const;
};

/// Where @p person stands at @p time_s [s]: along its path and back, at its speed (or where
/// the simulation placed them, WorldPerson::placed).
Point2 personPosition(const WorldPerson& person, double time_s);
/// Heading of @p person at @p time_s (along its motion; standing: facing_rad; placed: theirs)
/// [rad].
double personHeading(const WorldPerson& person, double time_s);

/**
 * Loads and validates @p path. Errors (ConfigError) name the file and the entry, e.g.
 * "corridor.world.yaml: key 'landmarks[3].node' 'G' is not a node". Checked: every key known,
 * ids unique (tags across landmarks, obstacles and people), each node with exactly the
 * indices 1-4, landmark tags within 5 cm of a wall, marker ids unique and in 0-586, obstacles and
 * people not inside walls.
 */
World loadWorld(const std::string& path);

}  // namespace rfid_stereo_nav::core
