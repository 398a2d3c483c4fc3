#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/marker_pattern.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace rfid_stereo_nav::core
{
namespace
{

using V3 = Eigen::Vector3f;

// Value noise: a hash per lattice point, bilinear in between; in [0, 1).
inline float hash2(int x, int y)
{
  std::uint32_t h =
      static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return static_cast<float>((h ^ (h >> 16)) & 0xFFFFu) / 65536.0f;
}

inline float noise2(float x, float y)
{
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float tx = x - fx, ty = y - fy;
  const float a = hash2(ix, iy), b = hash2(ix + 1, iy), c = hash2(ix, iy + 1),
              d = hash2(ix + 1, iy + 1);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

inline float fract(float v)
{
  return v - std::floor(v);
}

/// Texture coordinates of a point on a surface [m]: along and up a wall, or x/y on the floor.
inline void surfaceCoordinates(const Triangle& t, const V3& p, float& s, float& u)
{
  if (std::abs(t.normal.z()) > 0.7f) {
    s = p.x();
    u = p.y();
  } else {
    s = -p.x() * t.normal.y() + p.y() * t.normal.x();
    u = p.z();
  }
}

const V3 kInkBlack(25, 25, 25), kPaperWhite(235, 235, 235);

/// A printed AprilTag at square coordinates (a, b) in [0, 1] (a to the right, b up): a quiet
/// zone of one cell, then the 8 x 8 cells; beyond the square, paper (the wall is close to it).
V3 markerColour(int marker_id, float a, float b)
{
  const int col = static_cast<int>(std::floor(a * kMarkerSquareCells)) - 1;
  const int row = kMarkerCells - 1 - (static_cast<int>(std::floor(b * kMarkerSquareCells)) - 1);
  if (col < 0 || col >= kMarkerCells || row < 0 || row >= kMarkerCells) return kPaperWhite;
  return (aprilTag36h11Cells(marker_id) >> (row * kMarkerCells + col)) & 1u ? kInkBlack
                                                                             : kPaperWhite;
}

/// The surface colour at @p p (BGR, 0-255) before lighting.
V3 surfaceColour(const Triangle& t, const V3& p)
{
  float s = 0, u = 0;
  switch (t.material) {
    case Material::kPlaster: {
      surfaceCoordinates(t, p, s, u);
      // Three octaves: the finest (about 2 px at 2.5 m) is what stereo matching locks onto.
      const float n = 0.4f * noise2(s * 150.0f, u * 150.0f) + 0.4f * noise2(s * 45.0f, u * 45.0f) +
                      0.2f * noise2(s * 9.0f, u * 9.0f);
      return V3(190, 198, 205) * (0.72f + 0.4f * n);
    }
    case Material::kBrick: {
      surfaceCoordinates(t, p, s, u);
      const float row_f = u / 0.075f;
      const int row = static_cast<int>(std::floor(row_f));
      const float col_f = (s + (row & 1) * 0.11f) / 0.22f;
      const int col = static_cast<int>(std::floor(col_f));
      if (fract(row_f) < 0.13f || fract(col_f) < 0.045f) return V3(165, 170, 175);
      // Per-brick shade plus fine grain: matchable inside a brick, not only at the mortar.
      const float v = 0.7f + 0.3f * hash2(row, col) + 0.25f * noise2(s * 90.0f, u * 90.0f);
      return V3(55, 70, 150) * v;
    }
    case Material::kWood: {
      surfaceCoordinates(t, p, s, u);
      const float grain = std::sin(u * 50.0f + 8.0f * noise2(s * 3.0f, u * 3.0f));
      const float v = 0.8f + 0.12f * grain + 0.15f * noise2(s * 70.0f, u * 20.0f);
      return V3(70, 115, 165) * v;
    }
    case Material::kTiles: {
      surfaceCoordinates(t, p, s, u);
      const float a = s / 0.3f, b = u / 0.3f;
      if (fract(a) < 0.03f || fract(b) < 0.03f) return V3(90, 90, 95);
      const float v =
          0.8f + 0.25f * hash2(static_cast<int>(std::floor(a)), static_cast<int>(std::floor(b))) +
          0.12f * noise2(s * 50.0f, u * 50.0f);
      return V3(175, 180, 178) * v;
    }
    case Material::kGlass: {
      surfaceCoordinates(t, p, s, u);
      return V3(200, 185, 160) * (0.85f + 0.15f * noise2(s * 4.0f, u * 4.0f));
    }
    case Material::kCeiling:
      return V3(225, 228, 230) * (0.92f + 0.08f * noise2(p.x() * 20.0f, p.y() * 20.0f));
    case Material::kFabric: {
      // Weave (about 1 cm) and folds (about 4 cm): plain cloth still has the centimetre-scale
      // shading stereo matches on, which the weave alone loses at half resolution.
      const float a = p.x() + p.z(), b = p.y() - p.z();
      const float n = 0.55f * noise2(a * 120.0f, b * 120.0f) + 0.45f * noise2(a * 25.0f, b * 25.0f);
      return t.colour * (0.8f + 0.3f * n);
    }
    case Material::kSkin: {
      // Pores and, coarser, the face's features and hair (about 3 cm).
      const float a = p.x() + p.z(), b = p.y() + 0.5f * p.z();
      return t.colour *
             (0.82f + 0.12f * noise2(a * 80.0f, b * 80.0f) + 0.16f * noise2(a * 30.0f, b * 30.0f));
    }
    case Material::kTag: {
      const V3 d = p - t.origin;
      const float a = d.dot(t.u_axis) / t.size_m, b = d.dot(t.v_axis) / t.size_m;
      if (t.marker_id >= 0) return markerColour(t.marker_id, a, b);
      // A black border of one sixth, then 4 x 4 cells from the pattern, white for 0.
      if (a < 1.0f / 6 || a > 5.0f / 6 || b < 1.0f / 6 || b > 5.0f / 6) return V3(25, 25, 25);
      const int cx = std::min(3, static_cast<int>((a - 1.0f / 6) * 6.0f));
      const int cy = std::min(3, static_cast<int>((b - 1.0f / 6) * 6.0f));
      const auto pattern = static_cast<std::uint32_t>(t.colour.x());
      return (pattern >> (cy * 4 + cx)) & 1u ? V3(25, 25, 25) : V3(235, 235, 235);
    }
  }
  return V3(128, 128, 128);
}

/**
 * A marker's colour averaged over pixel (x, y): 4 x 4 rays through the pixel met with the
 * marker's plane. One sample per pixel, as the other textures get, aliases a marker's cells at
 * 3 px per cell (a 15 cm marker at 4 m) into a code the detector cannot read; a camera
 * integrates over the pixel.
 */
V3 markerPixel(const Triangle& t, const Eigen::Matrix3f& r, const V3& centre, float x, float y,
               float inv_fx, float inv_fy, float cx, float cy)
{
  constexpr int kSub = 4;
  const float plane = t.normal.dot(t.origin - centre);
  V3 sum(0, 0, 0);
  for (int j = 0; j < kSub; ++j) {
    for (int i = 0; i < kSub; ++i) {
      const float sx = x - 0.5f + (i + 0.5f) / kSub, sy = y - 0.5f + (j + 0.5f) / kSub;
      const V3 ray = r * V3((sx - cx) * inv_fx, (sy - cy) * inv_fy, 1.0f);
      const float along = t.normal.dot(ray);
      if (std::abs(along) < 1e-9f) {
        sum += kPaperWhite;
        continue;
      }
      const V3 d = centre + ray * (plane / along) - t.origin;
      sum += markerColour(t.marker_id, d.dot(t.u_axis) / t.size_m, d.dot(t.v_axis) / t.size_m);
    }
  }
  return sum / static_cast<float>(kSub * kSub);
}

}  // namespace

void StereoCameraModel::validate() const
{
  if (width < 16 || height < 16) throw ConfigError("stereo camera: width and height must be >= 16");
  if (!(horizontal_fov_rad > 0.05 && horizontal_fov_rad < 3.0)) {
    throw ConfigError("stereo camera: horizontal_fov_rad must be in (0.05, 3)");
  }
  if (!(baseline_m > 0.0)) throw ConfigError("stereo camera: baseline_m must be > 0");
}

StereoRenderer::StereoRenderer(const StereoCameraModel& camera, const RenderOptions& options)
    : camera_(camera), options_(options)
{
  camera_.validate();
  const std::size_t n =
      static_cast<std::size_t>(camera_.width) * static_cast<std::size_t>(camera_.height);
  zbuffer_.resize(n);
  ids_.resize(n);
  // A table of Gaussian samples, read at a different offset each frame: noise costs a look-up.
  std::mt19937 rng(options_.seed);
  std::normal_distribution<float> g(0.0f, static_cast<float>(options_.noise_sigma));
  noise_.resize(1 << 18);
  for (float& v : noise_) v = g(rng);
  if (camera_.k1 != 0.0 || camera_.k2 != 0.0) {
    // For each pixel of the distorted image, where it lies in the ideal image.
    const cv::Matx33d k(camera_.fx(), 0, camera_.cx(), 0, camera_.fy(), camera_.cy(), 0, 0, 1);
    const cv::Vec4d dist(camera_.k1, camera_.k2, 0, 0);
    std::vector<cv::Point2f> pixels, ideal;
    for (int y = 0; y < camera_.height; ++y) {
      for (int x = 0; x < camera_.width; ++x)
        pixels.emplace_back(static_cast<float>(x), static_cast<float>(y));
    }
    cv::undistortPoints(pixels, ideal, k, dist, cv::noArray(), k);
    distort_x_.create(camera_.height, camera_.width, CV_32FC1);
    distort_y_.create(camera_.height, camera_.width, CV_32FC1);
    for (int i = 0; i < static_cast<int>(ideal.size()); ++i) {
      distort_x_.at<float>(i / camera_.width, i % camera_.width) =
          ideal[static_cast<std::size_t>(i)].x;
      distort_y_.at<float>(i / camera_.width, i % camera_.width) =
          ideal[static_cast<std::size_t>(i)].y;
    }
  }
}

void StereoRenderer::rasterize(const Scene& scene, const Eigen::Isometry3d& optical_in_map)
{
  const int w = camera_.width, h = camera_.height;
  std::fill(zbuffer_.begin(), zbuffer_.end(), std::numeric_limits<float>::infinity());
  std::fill(ids_.begin(), ids_.end(), -1);
  const Eigen::Matrix3f r = optical_in_map.rotation().transpose().cast<float>();
  const V3 t = -(r * optical_in_map.translation().cast<float>());
  const float fx = static_cast<float>(camera_.fx()), fy = static_cast<float>(camera_.fy());
  const float cx = static_cast<float>(camera_.cx()), cy = static_cast<float>(camera_.cy());
  const float near = static_cast<float>(options_.near_m);

  struct Projected
  {
    float u, v, inv_z;
  };
  for (std::size_t id = 0; id < scene.triangles.size(); ++id) {
    const Triangle& tri = scene.triangles[id];
    const V3 q[3] = {r * tri.a + t, r * tri.b + t, r * tri.c + t};
    if (q[0].z() < near && q[1].z() < near && q[2].z() < near) continue;
    // Clip against the near plane (Sutherland-Hodgman): at most 4 vertices remain.
    V3 poly[4];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
      const V3& a = q[i];
      const V3& b = q[(i + 1) % 3];
      const bool a_in = a.z() >= near, b_in = b.z() >= near;
      if (a_in) poly[n++] = a;
      if (a_in != b_in) poly[n++] = a + (b - a) * ((near - a.z()) / (b.z() - a.z()));
    }
    Projected p[4];
    float u_min = 1e30f, u_max = -1e30f, v_min = 1e30f, v_max = -1e30f;
    for (int i = 0; i < n; ++i) {
      const float iz = 1.0f / poly[i].z();
      p[i] = Projected{fx * poly[i].x() * iz + cx, fy * poly[i].y() * iz + cy, iz};
      u_min = std::min(u_min, p[i].u);
      u_max = std::max(u_max, p[i].u);
      v_min = std::min(v_min, p[i].v);
      v_max = std::max(v_max, p[i].v);
    }
    if (u_max < 0 || v_max < 0 || u_min > w - 1 || v_min > h - 1) continue;
    for (int k = 1; k + 1 < n; ++k) {
      const Projected& a = p[0];
      const Projected& b = p[k];
      const Projected& c = p[k + 1];
      const float area = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
      if (std::abs(area) < 1e-9f) continue;
      const float inv_area = 1.0f / area;
      const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({a.u, b.u, c.u}))));
      const int x1 = std::min(w - 1, static_cast<int>(std::floor(std::max({a.u, b.u, c.u}))));
      const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({a.v, b.v, c.v}))));
      const int y1 = std::min(h - 1, static_cast<int>(std::floor(std::max({a.v, b.v, c.v}))));
      // Barycentric weights are linear in x: start of each row plus a constant step.
      const float d0x = (b.v - c.v) * inv_area, d1x = (c.v - a.v) * inv_area;
      for (int y = y0; y <= y1; ++y) {
        const float fy_ = static_cast<float>(y);
        float b0 = ((b.u - static_cast<float>(x0)) * (c.v - fy_) -
                    (b.v - fy_) * (c.u - static_cast<float>(x0))) *
                   inv_area;
        float b1 = ((c.u - static_cast<float>(x0)) * (a.v - fy_) -
                    (c.v - fy_) * (a.u - static_cast<float>(x0))) *
                   inv_area;
        float* zrow = zbuffer_.data() + static_cast<std::ptrdiff_t>(y) * w;
        std::int32_t* irow = ids_.data() + static_cast<std::ptrdiff_t>(y) * w;
        for (int x = x0; x <= x1; ++x, b0 += d0x, b1 += d1x) {
          const float b2 = 1.0f - b0 - b1;
          if (b0 < 0.0f || b1 < 0.0f || b2 < 0.0f) continue;
          const float z = 1.0f / (b0 * a.inv_z + b1 * b.inv_z + b2 * c.inv_z);
          if (z < zrow[x]) {
            zrow[x] = z;
            irow[x] = static_cast<std::int32_t>(id);
          }
        }
      }
    }
  }
}

void StereoRenderer::shade(const Scene& scene, const Eigen::Isometry3d& optical_in_map,
                           cv::Mat& bgr)
{
  const int w = camera_.width, h = camera_.height;
  bgr.create(h, w, CV_8UC3);
  const Eigen::Matrix3f r = optical_in_map.rotation().cast<float>();
  const V3 t = optical_in_map.translation().cast<float>();
  const float inv_fx = static_cast<float>(1.0 / camera_.fx()),
              inv_fy = static_cast<float>(1.0 / camera_.fy());
  const float cx = static_cast<float>(camera_.cx()), cy = static_cast<float>(camera_.cy());
  const V3 light = V3(0.3f, 0.2f, 0.93f).normalized();
  const std::size_t noise_mask = noise_.size() - 1;
  std::size_t k = (static_cast<std::size_t>(frame_counter_++) * 7919u * 3u) & noise_mask;
  for (int y = 0; y < h; ++y) {
    cv::Vec3b* out = bgr.ptr<cv::Vec3b>(y);
    const float* zrow = zbuffer_.data() + static_cast<std::ptrdiff_t>(y) * w;
    const std::int32_t* irow = ids_.data() + static_cast<std::ptrdiff_t>(y) * w;
    const float ray_y = (static_cast<float>(y) - cy) * inv_fy;
    for (int x = 0; x < w; ++x) {
      V3 c(20, 20, 20);
      if (irow[x] >= 0) {
        const Triangle& tri = scene.triangles[static_cast<std::size_t>(irow[x])];
        const float z = zrow[x];
        const V3 p = r * V3((static_cast<float>(x) - cx) * inv_fx * z, ray_y * z, z) + t;
        // Two-sided Lambert under a light from above, plus ambient.
        const float lambert = std::abs(tri.normal.dot(light));
        const bool marker = tri.material == Material::kTag && tri.marker_id >= 0;
        const V3 surface = marker ? markerPixel(tri, r, t, static_cast<float>(x),
                                                static_cast<float>(y), inv_fx, inv_fy, cx, cy)
                                  : surfaceColour(tri, p);
        c = surface * (0.55f + 0.45f * lambert);
      }
      for (int ch = 0; ch < 3; ++ch) {
        const float v = c[ch] + noise_[k];
        k = (k + 1) & noise_mask;
        out[x][ch] = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f));
      }
    }
  }
}

void StereoRenderer::renderView(const Scene& scene, const Eigen::Isometry3d& optical_in_map,
                                cv::Mat& bgr, cv::Mat* depth, cv::Mat* labels)
{
  rasterize(scene, optical_in_map);
  shade(scene, optical_in_map, bgr);
  const int w = camera_.width, h = camera_.height;
  if (depth) {
    depth->create(h, w, CV_32FC1);
    for (int y = 0; y < h; ++y) {
      float* d = depth->ptr<float>(y);
      const float* z = zbuffer_.data() + static_cast<std::ptrdiff_t>(y) * w;
      for (int x = 0; x < w; ++x)
        d[x] = std::isfinite(z[x]) ? z[x] : std::numeric_limits<float>::quiet_NaN();
    }
  }
  if (labels) {
    labels->create(h, w, CV_16SC1);
    for (int y = 0; y < h; ++y) {
      std::int16_t* l = labels->ptr<std::int16_t>(y);
      const std::int32_t* id = ids_.data() + static_cast<std::ptrdiff_t>(y) * w;
      for (int x = 0; x < w; ++x) {
        l[x] = static_cast<std::int16_t>(
            id[x] < 0 ? -1 : scene.triangles[static_cast<std::size_t>(id[x])].object);
      }
    }
  }
  if (!distort_x_.empty()) {
    cv::Mat ideal = bgr.clone();
    cv::remap(ideal, bgr, distort_x_, distort_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    if (depth) {
      cv::Mat d = depth->clone();
      cv::remap(d, *depth, distort_x_, distort_y_, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    }
    if (labels) {
      cv::Mat l = labels->clone();
      cv::remap(l, *labels, distort_x_, distort_y_, cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                cv::Scalar(-1));
    }
  }
}

void StereoRenderer::render(const Scene& scene, const Eigen::Isometry3d& left_in_map,
                            StereoFrame& frame)
{
  renderView(scene, left_in_map, frame.left, &frame.depth, &frame.labels);
  const Eigen::Isometry3d right = left_in_map * Eigen::Translation3d(camera_.baseline_m, 0.0, 0.0);
  renderView(scene, right, frame.right, nullptr, nullptr);
}

}  // namespace rfid_stereo_nav::core
