#include "rfid_stereo_nav/core/sim/scene.h"

#include "rfid_stereo_nav/core/common/crc16.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rfid_stereo_nav::core
{
namespace
{

using V3 = Eigen::Vector3f;

/// OpenCV-style HSV (hue 0-179, s and v 0-255) to BGR 0-255.
V3 hsvToBgr(double hue, double s, double v)
{
  const double h = std::fmod(hue * 2.0, 360.0) / 60.0;
  const double c = v * s / 255.0;
  const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  if (h < 1) {
    r = c, g = x;
  } else if (h < 2) {
    r = x, g = c;
  } else if (h < 3) {
    g = c, b = x;
  } else if (h < 4) {
    g = x, b = c;
  } else if (h < 5) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const double m = v - c;
  return V3(static_cast<float>(b + m), static_cast<float>(g + m), static_cast<float>(r + m));
}

class Builder
{
 public:
  explicit Builder(Scene& scene) : scene_(scene) {}

  void quad(const V3& p0, const V3& p1, const V3& p2, const V3& p3, Material m, const V3& colour,
            int object)
  {
    V3 n = (p1 - p0).cross(p3 - p0);
    if (n.norm() < 1e-9f) return;
    n.normalize();
    add(p0, p1, p2, n, m, colour, object);
    add(p0, p2, p3, n, m, colour, object);
  }

  /// A box on the floor plan: centre (x, y), heading yaw, extents along its own axes [m],
  /// from height z0 to z1.
  void box(double x, double y, double yaw, double length, double width, double z0, double z1,
           Material m, const V3& colour, int object)
  {
    const float c = static_cast<float>(std::cos(yaw)), s = static_cast<float>(std::sin(yaw));
    const V3 ex(c, s, 0), ey(-s, c, 0);
    const V3 o(static_cast<float>(x), static_cast<float>(y), 0.0f);
    const float hl = static_cast<float>(length / 2), hw = static_cast<float>(width / 2);
    auto corner = [&](float sx, float sy, double z) {
      return V3(o + sx * hl * ex + sy * hw * ey + V3(0, 0, static_cast<float>(z)));
    };
    const V3 a0 = corner(-1, -1, z0), b0 = corner(1, -1, z0), c0 = corner(1, 1, z0),
             d0 = corner(-1, 1, z0);
    const V3 a1 = corner(-1, -1, z1), b1 = corner(1, -1, z1), c1 = corner(1, 1, z1),
             d1 = corner(-1, 1, z1);
    quad(a1, b1, c1, d1, m, colour, object);  // top, normal +z
    quad(a0, d0, c0, b0, m, colour, object);  // bottom
    quad(a0, b0, b1, a1, m, colour, object);  // -y side
    quad(c0, d0, d1, c1, m, colour, object);  // +y side
    quad(b0, c0, c1, b1, m, colour, object);  // +x side
    quad(d0, a0, a1, d1, m, colour, object);  // -x side
  }

  /// A low-poly sphere (the head).
  void sphere(const V3& centre, float radius, Material m, const V3& colour, int object)
  {
    const int slices = 10, stacks = 6;
    auto at = [&](int i, int j) {
      const double th = M_PI * j / stacks, ph = 2.0 * M_PI * i / slices;
      return V3(centre + radius * V3(static_cast<float>(std::sin(th) * std::cos(ph)),
                                     static_cast<float>(std::sin(th) * std::sin(ph)),
                                     static_cast<float>(std::cos(th))));
    };
    for (int j = 0; j < stacks; ++j) {
      for (int i = 0; i < slices; ++i) {
        const V3 p0 = at(i, j), p1 = at(i, j + 1), p2 = at(i + 1, j + 1), p3 = at(i + 1, j);
        const V3 n = (0.25f * (p0 + p1 + p2 + p3) - centre).normalized();
        add(p0, p1, p2, n, m, colour, object);
        add(p0, p2, p3, n, m, colour, object);
      }
    }
  }

  void add(const V3& a, const V3& b, const V3& c, const V3& n, Material m, const V3& colour,
           int object)
  {
    if ((b - a).cross(c - a).norm() < 1e-12f) return;  // degenerate (sphere poles)
    Triangle t;
    t.a = a;
    t.b = b;
    t.c = c;
    t.normal = n;
    t.material = m;
    t.colour = colour;
    t.object = object;
    scene_.triangles.push_back(t);
  }

 private:
  Scene& scene_;
};

Material textureOf(const std::string& name)
{
  if (name == "brick") return Material::kBrick;
  if (name == "wood") return Material::kWood;
  if (name == "tiles") return Material::kTiles;
  if (name == "glass") return Material::kGlass;
  return Material::kPlaster;
}

V3 colourOf(const TagDescription& d)
{
  const double hue = 0.5 * (d.hue_min + d.hue_max);
  return hsvToBgr(hue, std::max<int>(d.sat_min, 150), std::max<int>(d.val_min, 170));
}

}  // namespace

std::uint16_t tagPattern(const std::string& tag_id)
{
  const std::uint16_t crc =
      crc16Xmodem(reinterpret_cast<const std::uint8_t*>(tag_id.data()), tag_id.size());
  // Never all one colour: the inner 4 x 4 cells always hold both.
  return crc == 0 || crc == 0xFFFF ? 0x5A5A : crc;
}

namespace
{

/// The walls, and the floor and ceiling 2 m beyond the walls' extent on every side.
void addRoom(Builder& b, const World& world)
{
  float x_min = 1e9f, x_max = -1e9f, y_min = 1e9f, y_max = -1e9f, top = 0.0f;
  for (const WorldWall& w : world.walls) {
    const V3 p0(static_cast<float>(w.from.x_m), static_cast<float>(w.from.y_m), 0.0f);
    const V3 p1(static_cast<float>(w.to.x_m), static_cast<float>(w.to.y_m), 0.0f);
    const V3 up(0, 0, static_cast<float>(w.height_m));
    b.quad(p0, p1, p1 + up, p0 + up, textureOf(w.texture), V3(0, 0, 0), -1);
    for (const V3& p : {p0, p1}) {
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
    top = std::max(top, static_cast<float>(w.height_m));
  }
  const float m = 2.0f;
  b.quad(V3(x_min - m, y_min - m, 0), V3(x_max + m, y_min - m, 0), V3(x_max + m, y_max + m, 0),
         V3(x_min - m, y_max + m, 0), textureOf(world.floor_texture), V3(0, 0, 0), -1);
  b.quad(V3(x_min - m, y_min - m, top), V3(x_min - m, y_max + m, top),
         V3(x_max + m, y_max + m, top), V3(x_max + m, y_min - m, top), Material::kCeiling,
         V3(0, 0, 0), -1);
}

/// A landmark tag's printed square, with the texture frame the renderer draws its pattern in.
void addLandmarkTag(Builder& b, Scene& scene, const WorldLandmarkTag& l)
{
  // Flat on the wall (just in front of it), or a blade sign across the wall at the tag.
  const bool blade = std::isfinite(l.marker_facing_rad);
  const double facing = blade ? l.marker_facing_rad : l.facing_rad;
  const V3 n(static_cast<float>(std::cos(facing)), static_cast<float>(std::sin(facing)), 0);
  const V3 u = V3(0, 0, 1).cross(n).normalized();  // left to right, seen from the front
  const V3 centre =
      V3(static_cast<float>(l.x_m), static_cast<float>(l.y_m), static_cast<float>(l.z_m)) +
      (blade ? 0.0f : 0.003f) * n;
  const float h = kTagSquareM / 2;
  const V3 origin = centre - h * u - h * V3(0, 0, 1);
  const std::size_t first = scene.triangles.size();
  b.quad(origin, origin + kTagSquareM * u, origin + kTagSquareM * u + kTagSquareM * V3(0, 0, 1),
         origin + kTagSquareM * V3(0, 0, 1), Material::kTag, V3(tagPattern(l.tag_id), 0, 0), -1);
  for (std::size_t i = first; i < scene.triangles.size(); ++i) {
    scene.triangles[i].origin = origin;
    scene.triangles[i].u_axis = u;
    scene.triangles[i].v_axis = V3(0, 0, 1);
    scene.triangles[i].size_m = kTagSquareM;
    scene.triangles[i].marker_id = l.marker_id;
  }
}

/// A chair (legs, seat, back) or a table (legs, top) as object @p id.
void addObstacle(Builder& b, const WorldObstacle& o, int id)
{
  const TagDescription& d = o.description;
  const V3 colour = colourOf(d);
  const double len = std::max(0.2, d.footprint_length_m), wid = std::max(0.2, d.footprint_width_m);
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  auto legs = [&](double z_top, double leg) {
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        const double lx = sx * (len / 2 - leg), ly = sy * (wid / 2 - leg);
        b.box(o.x_m + c * lx - s * ly, o.y_m + s * lx + c * ly, o.yaw_rad, leg, leg, 0.0, z_top,
              Material::kFabric, colour * 0.6f, id);
      }
    }
  };
  if (d.object_class == ObjectClass::kChair) {
    const double seat = 0.45;
    legs(seat - 0.04, 0.035);
    b.box(o.x_m, o.y_m, o.yaw_rad, len, wid, seat - 0.04, seat, Material::kFabric, colour, id);
    // The back along the chair's rear edge (its -x side), up to its height.
    const double bx = -len / 2 + 0.02;
    b.box(o.x_m + c * bx, o.y_m + s * bx, o.yaw_rad, 0.04, wid, seat,
          std::max(seat + 0.2, d.height_m), Material::kFabric, colour, id);
  } else {
    const double h = d.height_m > 0.1 ? d.height_m : 0.75;
    legs(h - 0.03, 0.05);
    b.box(o.x_m, o.y_m, o.yaw_rad, len, wid, h - 0.03, h, Material::kFabric, colour, id);
  }
}

/// A person (legs, body, arms, neck, head) where they are at @p time_s [s], as object @p id.
void addPerson(Builder& b, const WorldPerson& p, double time_s, int id)
{
  const Point2 at = personPosition(p, time_s);
  const double yaw = personHeading(p, time_s);
  const double h = p.height_m;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const V3 shirt = hsvToBgr(p.shirt_hue, 170, 190);
  const V3 trousers(70, 55, 50), skin(125, 160, 205);
  const double k = p.width_scale;
  auto side = [&](double offset) { return Point2{at.x_m - s * offset, at.y_m + c * offset}; };
  for (const double off : {-0.09 * k, 0.09 * k}) {
    const Point2 q = side(off);
    b.box(q.x_m, q.y_m, yaw, 0.14, 0.13 * k, 0.0, 0.47 * h, Material::kFabric, trousers, id);
  }
  b.box(at.x_m, at.y_m, yaw, 0.22, 0.38 * k, 0.47 * h, 0.81 * h, Material::kFabric, shirt, id);
  for (const double off : {-0.24 * k, 0.24 * k}) {
    const Point2 q = side(off);
    b.box(q.x_m, q.y_m, yaw, 0.1, 0.09 * k, 0.45 * h, 0.80 * h, Material::kFabric, shirt * 0.9f,
          id);
  }
  b.box(at.x_m, at.y_m, yaw, 0.1, 0.1, 0.81 * h, 0.85 * h, Material::kSkin, skin, id);
  b.sphere(V3(static_cast<float>(at.x_m), static_cast<float>(at.y_m),
              static_cast<float>(0.85 * h + 0.1)),
           0.105f, Material::kSkin, skin, id);
}

/// A printed figure 2 mm in front of the wall: a sheet, a body and a face on it.
void addPoster(Builder& b, const WorldDecoy& d, const V3& colour, int id)
{
  const double c = std::cos(d.yaw_rad), s = std::sin(d.yaw_rad);
  const double h = d.height_m;
  auto at = [&](double along, double z, double out) {
    return V3(static_cast<float>(d.x_m + c * out - s * along),
              static_cast<float>(d.y_m + s * out + c * along), static_cast<float>(z));
  };
  auto sheet = [&](double half_w, double z0, double z1, double out, Material m, const V3& col) {
    b.quad(at(-half_w, z0, out), at(half_w, z0, out), at(half_w, z1, out), at(-half_w, z1, out), m,
           col, id);
  };
  sheet(0.35, h - 1.0, h, 0.002, Material::kFabric, V3(225, 225, 225));
  sheet(0.2, h - 0.95, h - 0.35, 0.003, Material::kFabric, colour);
  sheet(0.08, h - 0.32, h - 0.1, 0.003, Material::kSkin, V3(125, 160, 205));
}

/// A pole on a foot, a hanger bar, a coat hanging from it (shoulders, sleeves, body).
void addCoatRack(Builder& b, const WorldDecoy& d, const V3& colour, int id)
{
  const double c = std::cos(d.yaw_rad), s = std::sin(d.yaw_rad);
  b.box(d.x_m, d.y_m, d.yaw_rad, 0.4, 0.4, 0.0, 0.03, Material::kWood, V3(60, 80, 110), id);
  b.box(d.x_m, d.y_m, d.yaw_rad, 0.04, 0.04, 0.03, d.height_m, Material::kWood, V3(60, 80, 110),
        id);
  const double top = d.height_m - 0.12;
  b.box(d.x_m, d.y_m, d.yaw_rad, 0.03, 0.42, top - 0.03, top, Material::kWood, V3(60, 80, 110), id);
  b.box(d.x_m, d.y_m, d.yaw_rad, 0.16, 0.44, top - 0.85, top - 0.03, Material::kFabric, colour, id);
  for (const double off : {-0.2, 0.2}) {
    b.box(d.x_m - s * off, d.y_m + c * off, d.yaw_rad, 0.08, 0.07, top - 0.75, top - 0.06,
          Material::kFabric, colour * 0.85f, id);
  }
}

/// Two or three cardboard boxes stacked, each a little turned.
void addBoxes(Builder& b, const WorldDecoy& d, int id)
{
  const double box_h = 0.5;
  int n = static_cast<int>(std::round(d.height_m / box_h));
  n = std::max(1, n);
  for (int i = 0; i < n; ++i) {
    const double z0 = i * d.height_m / n, z1 = (i + 1) * d.height_m / n;
    b.box(d.x_m, d.y_m, d.yaw_rad + 0.08 * (i % 2 ? 1 : -1), 0.45 - 0.04 * i, 0.55 - 0.05 * i, z0,
          z1, Material::kFabric, V3(90, 140, 175), id);
  }
}

void addDecoy(Builder& b, const WorldDecoy& d, int id)
{
  const V3 colour = hsvToBgr(d.hue, 150, 170);
  switch (d.kind) {
    case DecoyKind::kPoster:
      addPoster(b, d, colour, id);
      break;
    case DecoyKind::kCoatRack:
      addCoatRack(b, d, colour, id);
      break;
    case DecoyKind::kBoxes:
      addBoxes(b, d, id);
      break;
  }
}

/// Appends the scene object of the next solid's triangles; returns its index.
int addObject(Scene& scene, SceneObject object)
{
  const int id = static_cast<int>(scene.objects.size());
  scene.objects.push_back(std::move(object));
  return id;
}

}  // namespace

Scene buildScene(const World& world, double time_s)
{
  Scene scene;
  Builder b(scene);
  addRoom(b, world);
  for (const WorldLandmarkTag& l : world.landmarks) addLandmarkTag(b, scene, l);
  for (const WorldObstacle& o : world.obstacles) {
    addObstacle(b, o, addObject(scene, SceneObject{o.id, o.tag_id, o.description.object_class}));
  }
  for (const WorldPerson& p : world.people) {
    addPerson(b, p, time_s, addObject(scene, SceneObject{p.id, p.tag_id, ObjectClass::kPerson}));
  }
  for (const WorldDecoy& d : world.decoys) {
    addDecoy(b, d, addObject(scene, SceneObject{d.id, "", ObjectClass::kUnknown}));
  }
  return scene;
}

}  // namespace rfid_stereo_nav::core
