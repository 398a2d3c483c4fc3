#include "rfid_stereo_nav/core/sim/world.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/rfid_protocol.h"
#include "rfid_stereo_nav/core/drivers/tag_registry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace rfid_stereo_nav::core
{
namespace
{

Point2 point(const YamlParams& y, const std::string& key)
{
  const std::vector<double> v = y.requireNumbers(key);
  if (v.size() != 2) y.fail(key, "must be [x, y] in metres");
  return Point2{v[0], v[1]};
}

double distanceToSegment(const Point2& p, const WorldWall& w)
{
  const double dx = w.to.x_m - w.from.x_m, dy = w.to.y_m - w.from.y_m;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0
          ? std::clamp(((p.x_m - w.from.x_m) * dx + (p.y_m - w.from.y_m) * dy) / len2, 0.0, 1.0)
          : 0.0;
  return std::hypot(p.x_m - (w.from.x_m + t * dx), p.y_m - (w.from.y_m + t * dy));
}

double nearestWall(const Point2& p, const std::vector<WorldWall>& walls, const WorldWall** which)
{
  double best = 1e18;
  for (const WorldWall& w : walls) {
    const double d = distanceToSegment(p, w);
    if (d < best) {
      best = d;
      if (which) *which = &w;
    }
  }
  return best;
}

const std::set<std::string> kTextures{"plaster", "brick", "wood", "tiles", "glass"};

}  // namespace

const WorldNode* World::node(const std::string& id) const
{
  for (const WorldNode& n : nodes) {
    if (n.id == id) return &n;
  }
  return nullptr;
}

std::vector<std::pair<std::string, std::array<std::uint8_t, kTagMemoryBytes>>> World::tagMemories()
    const
{
  std::vector<std::pair<std::string, std::array<std::uint8_t, kTagMemoryBytes>>> out;
  for (const WorldLandmarkTag& l : landmarks) {
    TagDescription d;
    d.kind = TagKind::kLandmark;
    d.object_class = ObjectClass::kWallLandmark;
    d.world_x_m = l.x_m;
    d.world_y_m = l.y_m;
    d.world_z_m = l.z_m;
    d.node_id = static_cast<std::uint8_t>(node(l.node)->number);
    d.node_index = static_cast<std::uint8_t>(l.index);
    d.marker_id = l.marker_id;
    d.label = "node " + l.node + " tag " + std::to_string(l.index);
    out.emplace_back(l.tag_id, encodeTagMemory(d));
  }
  for (const WorldObstacle& o : obstacles)
    out.emplace_back(o.tag_id, encodeTagMemory(o.description));
  for (const WorldPerson& p : people) out.emplace_back(p.tag_id, encodeTagMemory(p.description));
  return out;
}

namespace
{

/// Tag ids and names (of nodes, obstacles, people and decoys) already taken in one world file.
struct TakenIds
{
  std::set<std::string> tag_ids, names;

  /// Fails on @p e unless @p id is a hex tag id not taken yet (compared in canonical form).
  void tag(const YamlParams& e, const std::string& id)
  {
    std::vector<std::uint8_t> bytes;
    if (!tagIdFromHex(id, bytes)) e.fail("tag_id", "'" + id + "' is not a hex tag id");
    if (!tag_ids.insert(tagIdToHex(bytes.data(), bytes.size())).second) {
      e.fail("tag_id", "'" + id + "' is used twice");
    }
  }

  /// Fails on @p e's @p key unless @p id is a non-empty name not taken yet.
  void name(const YamlParams& e, const std::string& key, const std::string& id)
  {
    if (id.empty()) e.fail(key, "must not be empty");
    if (!names.insert(id).second) e.fail(key, "'" + id + "' is used twice");
  }
};

/// Landmark tag indices taken per node id, and the AprilTag ids taken by landmark prints.
struct TakenLandmarks
{
  std::map<std::string, std::set<int>> indices;
  std::set<int> marker_ids;
};

void readHeader(const YamlParams& y, World& w)
{
  y.require("name", w.name);
  y.get("floor_texture", w.floor_texture);
  if (!kTextures.count(w.floor_texture)) y.fail("floor_texture", "is not a known texture");
  if (y.has("start")) {
    const YamlParams s = y.child("start");
    s.require("x_m", w.start_x_m);
    s.require("y_m", w.start_y_m);
    s.get("yaw_rad", w.start_yaw_rad);
    s.finish();
  }
}

void readWalls(const YamlParams& y, World& w)
{
  for (const YamlParams& e : y.childList("walls")) {
    WorldWall wall;
    wall.from = point(e, "from");
    wall.to = point(e, "to");
    e.get("height_m", wall.height_m);
    e.get("texture", wall.texture);
    e.finish();
    if (std::hypot(wall.to.x_m - wall.from.x_m, wall.to.y_m - wall.from.y_m) < 0.01) {
      e.fail("to", "must be at least 1 cm from 'from'");
    }
    if (!(wall.height_m > 0.0 && wall.height_m < 10.0)) e.fail("height_m", "must be in (0, 10) m");
    if (!kTextures.count(wall.texture)) e.fail("texture", "'" + wall.texture + "' is not known");
    w.walls.push_back(wall);
  }
  if (w.walls.empty()) y.fail("walls", "must list at least one wall");
}

void readNodes(const YamlParams& y, World& w, TakenIds& taken)
{
  if (!y.has("nodes")) return;
  std::set<int> numbers;
  for (const YamlParams& e : y.childList("nodes")) {
    WorldNode n;
    e.require("id", n.id);
    e.require("number", n.number);
    e.finish();
    taken.name(e, "id", n.id);
    if (n.number < 0 || n.number > 99) e.fail("number", "must be in [0, 99]");
    if (!numbers.insert(n.number).second) e.fail("number", "is used by two nodes");
    w.nodes.push_back(n);
  }
}

/// One landmark tag, checked against the nodes and walls read before it.
WorldLandmarkTag readLandmark(const YamlParams& e, const World& w, TakenIds& taken,
                              TakenLandmarks& landmarks)
{
  WorldLandmarkTag l;
  e.require("tag_id", l.tag_id);
  e.require("x_m", l.x_m);
  e.require("y_m", l.y_m);
  e.get("z_m", l.z_m);
  e.require("node", l.node);
  e.require("index", l.index);
  if (e.has("marker_id")) {
    e.require("marker_id", l.marker_id);
    if (l.marker_id < 0 || l.marker_id > kMaxMarkerId) {
      e.fail("marker_id", "must be an AprilTag 36h11 id in [0, 586]");
    }
    if (!landmarks.marker_ids.insert(l.marker_id).second) {
      e.fail("marker_id", std::to_string(l.marker_id) + " is used twice");
    }
  }
  if (e.has("marker_facing_rad")) {
    e.require("marker_facing_rad", l.marker_facing_rad);
    if (l.marker_id < 0) e.fail("marker_facing_rad", "only a tag with a marker_id has a print");
    if (!std::isfinite(l.marker_facing_rad)) e.fail("marker_facing_rad", "must be finite");
  }
  e.finish();
  taken.tag(e, l.tag_id);
  if (!w.node(l.node)) e.fail("node", "'" + l.node + "' is not a node");
  if (l.index < 1 || l.index > 4) e.fail("index", "must be 1-4");
  if (!landmarks.indices[l.node].insert(l.index).second) {
    e.fail("index", "is used twice in its node");
  }
  const WorldWall* wall = nullptr;
  // A blade sign's bracket holds the tag and print off the wall.
  const bool blade = std::isfinite(l.marker_facing_rad);
  if (nearestWall(Point2{l.x_m, l.y_m}, w.walls, &wall) > (blade ? 0.15 : 0.05)) {
    e.fail("x_m", blade ? "the tag is not on a bracket (more than 15 cm from every wall)"
                        : "the tag is not on a wall (more than 5 cm from every wall)");
  }
  return l;
}

/// The landmark tags; returns the indices taken per node.
std::map<std::string, std::set<int>> readLandmarks(const YamlParams& y, World& w, TakenIds& taken)
{
  TakenLandmarks landmarks;
  if (y.has("landmarks")) {
    for (const YamlParams& e : y.childList("landmarks"))
      w.landmarks.push_back(readLandmark(e, w, taken, landmarks));
  }
  return landmarks.indices;
}

/// Fails unless every node has the landmark tags 1-4; places each node at their centroid.
void placeNodes(const YamlParams& y, World& w, std::map<std::string, std::set<int>>& indices)
{
  for (WorldNode& n : w.nodes) {
    if (indices[n.id] != std::set<int>{1, 2, 3, 4}) {
      y.fail("nodes", "node '" + n.id + "' needs exactly the landmark tags 1, 2, 3 and 4");
    }
    double sx = 0.0, sy = 0.0;
    for (const WorldLandmarkTag& l : w.landmarks) {
      if (l.node != n.id) continue;
      sx += 0.25 * l.x_m;
      sy += 0.25 * l.y_m;
    }
    n.x_m = sx;
    n.y_m = sy;
  }
}

/// A tag faces away from its wall, towards its node's centre (the free space between).
void faceLandmarks(World& w)
{
  for (WorldLandmarkTag& l : w.landmarks) {
    const WorldWall* wall = nullptr;
    nearestWall(Point2{l.x_m, l.y_m}, w.walls, &wall);
    const double dx = wall->to.x_m - wall->from.x_m, dy = wall->to.y_m - wall->from.y_m;
    double nx = -dy, ny = dx;
    const WorldNode* n = w.node(l.node);
    if (nx * (n->x_m - l.x_m) + ny * (n->y_m - l.y_m) < 0.0) {
      nx = -nx;
      ny = -ny;
    }
    l.facing_rad = std::atan2(ny, nx);
  }
}

void readObstacles(const YamlParams& y, World& w, TakenIds& taken)
{
  if (!y.has("obstacles")) return;
  for (const YamlParams& e : y.childList("obstacles")) {
    WorldObstacle o;
    e.require("id", o.id);
    e.require("tag_id", o.tag_id);
    e.require("x_m", o.x_m);
    e.require("y_m", o.y_m);
    e.get("yaw_rad", o.yaw_rad);
    o.description = readTagDescription(e.child("description"));
    e.finish();
    taken.name(e, "id", o.id);
    taken.tag(e, o.tag_id);
    if (o.description.kind != TagKind::kObstacle) e.fail("description", "kind must be obstacle");
    if (!(o.description.radius_m > 0.0)) e.fail("description", "radius_m must be > 0");
    if (nearestWall(Point2{o.x_m, o.y_m}, w.walls, nullptr) < 0.1) {
      e.fail("x_m", "the obstacle stands in a wall (its centre within 10 cm of one)");
    }
    w.obstacles.push_back(o);
  }
}

/// One person, checked against the walls.
WorldPerson readPerson(const YamlParams& e, const World& w, TakenIds& taken)
{
  WorldPerson p;
  e.require("id", p.id);
  e.require("tag_id", p.tag_id);
  const std::vector<double> flat = e.requireNumbers("path");
  if (flat.empty() || flat.size() % 2 != 0)
    e.fail("path", "must be [x0, y0, x1, y1, ...] in metres");
  for (std::size_t i = 0; i < flat.size(); i += 2) p.path.push_back(Point2{flat[i], flat[i + 1]});
  e.get("speed_mps", p.speed_mps);
  e.get("height_m", p.height_m);
  e.get("width_scale", p.width_scale);
  e.get("facing_rad", p.facing_rad);
  int hue = p.shirt_hue;
  e.get("shirt_hue", hue);
  p.description.kind = TagKind::kPerson;
  p.description.object_class = ObjectClass::kPerson;
  p.description.radius_m = 0.3;
  p.description.height_m = p.height_m;
  p.description.label = p.id;
  if (e.has("description")) p.description = readTagDescription(e.child("description"));
  e.finish();
  taken.name(e, "id", p.id);
  taken.tag(e, p.tag_id);
  if (hue < 0 || hue > 179) e.fail("shirt_hue", "must be an OpenCV hue, 0-179");
  p.shirt_hue = static_cast<std::uint8_t>(hue);
  if (!(p.speed_mps >= 0.0 && p.speed_mps <= 2.5)) e.fail("speed_mps", "must be in [0, 2.5]");
  if (p.path.size() > 1 && !(p.speed_mps > 0.0)) {
    e.fail("speed_mps", "a walking person needs a speed");
  }
  if (!(p.height_m > 0.5 && p.height_m < 2.3)) e.fail("height_m", "must be in (0.5, 2.3) m");
  if (!(p.width_scale >= 0.7 && p.width_scale <= 1.3)) {
    e.fail("width_scale", "must be in [0.7, 1.3]");
  }
  for (const Point2& q : p.path) {
    if (nearestWall(q, w.walls, nullptr) < 0.2) e.fail("path", "passes within 20 cm of a wall");
  }
  return p;
}

void readPeople(const YamlParams& y, World& w, TakenIds& taken)
{
  if (!y.has("people")) return;
  for (const YamlParams& e : y.childList("people")) w.people.push_back(readPerson(e, w, taken));
}

WorldDecoy readDecoy(const YamlParams& e, TakenIds& taken)
{
  WorldDecoy d;
  std::string kind;
  e.require("id", d.id);
  e.require("kind", kind);
  e.require("x_m", d.x_m);
  e.require("y_m", d.y_m);
  e.get("yaw_rad", d.yaw_rad);
  e.get("height_m", d.height_m);
  int hue = d.hue;
  e.get("hue", hue);
  e.finish();
  taken.name(e, "id", d.id);
  if (kind == "poster")
    d.kind = DecoyKind::kPoster;
  else if (kind == "coat_rack")
    d.kind = DecoyKind::kCoatRack;
  else if (kind == "boxes")
    d.kind = DecoyKind::kBoxes;
  else
    e.fail("kind", "must be poster, coat_rack or boxes, not '" + kind + "'");
  if (hue < 0 || hue > 179) e.fail("hue", "must be an OpenCV hue, 0-179");
  d.hue = static_cast<std::uint8_t>(hue);
  if (!(d.height_m > 0.3 && d.height_m < 2.5)) e.fail("height_m", "must be in (0.3, 2.5) m");
  return d;
}

void readDecoys(const YamlParams& y, World& w, TakenIds& taken)
{
  if (!y.has("decoys")) return;
  for (const YamlParams& e : y.childList("decoys")) w.decoys.push_back(readDecoy(e, taken));
}

}  // namespace

World loadWorld(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  World w;
  w.file = path;
  readHeader(y, w);
  readWalls(y, w);
  TakenIds taken;
  readNodes(y, w, taken);
  std::map<std::string, std::set<int>> indices = readLandmarks(y, w, taken);
  placeNodes(y, w, indices);
  faceLandmarks(w);
  readObstacles(y, w, taken);
  readPeople(y, w, taken);
  readDecoys(y, w, taken);
  y.finish();
  return w;
}

const char* toString(DecoyKind kind)
{
  switch (kind) {
    case DecoyKind::kPoster:
      return "poster";
    case DecoyKind::kCoatRack:
      return "coat_rack";
    case DecoyKind::kBoxes:
      return "boxes";
  }
  return "unknown";
}

Point2 personPosition(const WorldPerson& p, double time_s)
{
  if (p.placed) return p.placed->at;
  if (p.path.size() < 2 || p.speed_mps <= 0.0) return p.path.front();
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < p.path.size(); ++i) {
    cumulative.push_back(cumulative.back() + std::hypot(p.path[i].x_m - p.path[i - 1].x_m,
                                                        p.path[i].y_m - p.path[i - 1].y_m));
  }
  const double length = cumulative.back();
  // Back and forth: a period of twice the path's length.
  double s = std::fmod(p.speed_mps * std::max(0.0, time_s), 2.0 * length);
  if (s > length) s = 2.0 * length - s;
  std::size_t i = 1;
  while (i + 1 < cumulative.size() && cumulative[i] < s) ++i;
  const double f = (s - cumulative[i - 1]) / std::max(1e-9, cumulative[i] - cumulative[i - 1]);
  return Point2{p.path[i - 1].x_m + f * (p.path[i].x_m - p.path[i - 1].x_m),
                p.path[i - 1].y_m + f * (p.path[i].y_m - p.path[i - 1].y_m)};
}

double personHeading(const WorldPerson& p, double time_s)
{
  if (p.placed) return p.placed->heading_rad;
  if (p.path.size() < 2 || p.speed_mps <= 0.0) return p.facing_rad;
  const Point2 a = personPosition(p, time_s), b = personPosition(p, time_s + 0.05);
  return std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
}

}  // namespace rfid_stereo_nav::core
