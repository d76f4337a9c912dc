#include "scene/camera.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vkphong {

double native_aspect(const Camera& camera) {
  return camera.projection == Camera::Projection::Perspective ? camera.aspect_ratio : camera.xmag / camera.ymag;
}

bool aspect_differs(const Camera& camera, int width, int height) {
  const double native = native_aspect(camera);
  if (!(native > 0.0)) return false;
  // The default height, lround(width / native), is off by at most half a row.
  const double image = double(width) / double(height);
  return std::abs(image / native - 1.0) > 1.0 / double(height);
}

glm::dvec4 homogeneous_eye(const Camera& camera) {
  if (camera.projection == Camera::Projection::Perspective) return glm::dvec4(camera.eye(), 1.0);
  return glm::dvec4(glm::normalize(glm::dvec3(camera.camera_to_world[2])), 0.0);
}

glm::dmat4 view_matrix(const Camera& camera) { return glm::inverse(camera.camera_to_world); }

glm::dmat4 projection_matrix(const Camera& camera, double aspect) {
  glm::dmat4 p(0.0);  // p[column][row]
  const double n = camera.znear, f = camera.zfar;
  if (camera.projection == Camera::Projection::Perspective) {
    const double t = std::tan(camera.yfov / 2.0);
    p[0][0] = 1.0 / (aspect * t);
    p[1][1] = -1.0 / t;  // Vulkan's y points down
    p[2][3] = -1.0;      // w = -z_eye, the distance along the view axis
    if (f > 0.0) {       // depth = 1 at z = -n, 0 at z = -f
      p[2][2] = n / (f - n);
      p[3][2] = n * f / (f - n);
    } else {             // infinite far plane: depth = n / distance
      p[3][2] = n;
    }
  } else {
    p[0][0] = 1.0 / (camera.ymag * aspect);
    p[1][1] = -1.0 / camera.ymag;
    p[2][2] = 1.0 / (f - n);  // depth = (f + z) / (f - n)
    p[3][2] = f / (f - n);
    p[3][3] = 1.0;
  }
  return p;
}

Ray pixel_ray(const Camera& camera, int width, int height, int x, int y) {
  const double ndc_x = 2.0 * (x + 0.5) / width - 1.0;
  const double ndc_y = 2.0 * (y + 0.5) / height - 1.0;  // -1 is the top row
  const double aspect = double(width) / double(height);
  glm::dvec3 origin_cam(0.0), dir_cam(0.0, 0.0, -1.0);
  if (camera.projection == Camera::Projection::Perspective) {
    const double t = std::tan(camera.yfov / 2.0);
    dir_cam = glm::dvec3(ndc_x * aspect * t, -ndc_y * t, -1.0);
  } else {
    origin_cam = glm::dvec3(ndc_x * camera.ymag * aspect, -ndc_y * camera.ymag, 0.0);
  }
  const glm::dmat4& m = camera.camera_to_world;
  Ray r;
  r.origin = glm::dvec3(m * glm::dvec4(origin_cam, 1.0));
  r.direction = glm::normalize(glm::dvec3(m * glm::dvec4(dir_cam, 0.0)));
  return r;
}

namespace {

// The framing camera's placement in its own frame (right, up, back) from the
// bounds' centre: the eye at centre + shift.x right + shift.y up + distance back.
struct Placement {
  glm::dvec2 shift{0.0};
  double distance = 0.0;
  double nearest_depth = 0.0;
};

// The root of a decreasing f in [lo, hi] (f(lo) >= 0 >= f(hi)), to `tolerance`:
// regula falsi with the Illinois rule (the stale end's value halved), which
// keeps the bracket and converges superlinearly.
template <typename F>
double centre_of(F f, double lo, double hi, double tolerance) {
  if (!(hi - lo > tolerance)) return 0.5 * (lo + hi);
  double f_lo = f(lo), f_hi = f(hi), x = 0.5 * (lo + hi);
  int kept = 0;  // which end was kept last: -1 lo, +1 hi
  for (int i = 0; i < 100 && hi - lo > tolerance; ++i) {
    x = f_lo > f_hi ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::abs(fx) < 1e-13) break;
    if (fx > 0.0) {
      lo = x, f_lo = fx;
      if (kept == -1) f_hi *= 0.5;
      kept = -1;
    } else {
      hi = x, f_hi = fx;
      if (kept == +1) f_lo *= 0.5;
      kept = +1;
    }
  }
  return x;
}

// A point q (camera-frame coordinates from the centre, z towards the eye) lies
// at depth d - q.z and projects to (q.x - sx) / depth on the image plane at
// distance 1, whose half extents with the margin are f = (fx, fy). Every
// point fits on an axis iff some shift s has |q_i - s| <= f (d - z_i) for all
// i, i.e. for every pair q_i.a - q_j.a <= f.a (2d - z_i - z_j): the smallest d is
// the largest such bound over both axes, max_i (q_i.a / f.a + z_i) / 2 +
// max_j (-q_j.a / f.a + z_j) / 2; s is then the shift that centres the
// points' projection (on the axis that sets d the only one that fits).
Placement place(const std::vector<glm::dvec3>& q, const glm::dvec2& f, double min_gap) {
  Placement p;
  glm::dvec2 plus(-INFINITY), minus(-INFINITY);
  double nearest_z = -INFINITY;
  for (const glm::dvec3& v : q) {
    for (int a = 0; a < 2; ++a) {
      plus[a] = std::max(plus[a], 0.5 * (v[a] / f[a] + v.z));
      minus[a] = std::max(minus[a], 0.5 * (-v[a] / f[a] + v.z));
    }
    nearest_z = std::max(nearest_z, v.z);
  }
  p.distance = std::max({plus.x + minus.x, plus.y + minus.y, nearest_z + min_gap});  // never on or behind a point
  for (int a = 0; a < 2; ++a) {
    double lo = -INFINITY, hi = INFINITY;  // the shifts that keep every point inside
    for (const glm::dvec3& v : q) {
      lo = std::max(lo, v[a] - f[a] * (p.distance - v.z));
      hi = std::min(hi, v[a] + f[a] * (p.distance - v.z));
    }
    // Centred: the furthest projection on one side, max (q.a - s) / depth,
    // falls as s grows and the other side's rises; where they meet lies in
    // [lo, hi] (it minimises the larger of the two): found by regula falsi
    // (Illinois), a handful of passes over the points where bisection needs ~35.
    auto unbalance = [&](double shift) {
      double plus_side = -INFINITY, minus_side = -INFINITY;
      for (const glm::dvec3& v : q) {
        const double x = (v[a] - shift) / (p.distance - v.z);
        plus_side = std::max(plus_side, x);
        minus_side = std::max(minus_side, -x);
      }
      return plus_side - minus_side;  // decreasing in shift: >= 0 at lo, <= 0 at hi
    };
    p.shift[a] = centre_of(unbalance, lo, hi, 1e-10 * p.distance);
  }
  p.nearest_depth = p.distance - nearest_z;
  return p;
}

}  // namespace

Camera framing_camera(const std::vector<glm::dvec3>& points, double aspect) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::dvec3& v : points) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const glm::dvec3 centre = points.empty() ? glm::dvec3(0.0) : 0.5 * (lo + hi);
  double size = points.empty() ? 0.0 : 0.5 * glm::length(hi - lo);
  Camera c;
  c.name = "vkphong framing camera";
  c.synthesized = true;
  c.yfov = kFramingYfov;
  // Camera frame: back (+Z local) points from the scene to the eye, tilted up
  // by the elevation about the world X axis, which stays the image's right.
  const double e = kFramingElevation;
  const glm::dvec3 right(1.0, 0.0, 0.0), up(0.0, std::cos(e), -std::sin(e)), back(0.0, std::sin(e), std::cos(e));
  std::vector<glm::dvec3> q;
  if (!(size > 0.0) || !std::isfinite(size)) {  // a point (or nothing): frame a unit sphere's box around it
    size = 1.0;
    for (int k = 0; k < 8; ++k)
      q.push_back(glm::dvec3(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0) / std::sqrt(3.0));
  } else {
    q.reserve(points.size());
    for (const glm::dvec3& v : points) q.push_back(glm::dvec3(glm::dot(v - centre, right), glm::dot(v - centre, up),
                                                              glm::dot(v - centre, back)));
  }
  const double fy = (1.0 - kFramingMargin) * std::tan(c.yfov / 2.0);
  const Placement p = place(q, glm::dvec2(fy * aspect, fy), 1e-3 * size);
  c.camera_to_world = glm::dmat4(glm::dvec4(right, 0.0), glm::dvec4(up, 0.0), glm::dvec4(back, 0.0),
                                 glm::dvec4(centre + p.shift.x * right + p.shift.y * up + p.distance * back, 1.0));
  c.znear = std::max(0.5 * p.nearest_depth, 1e-6 * p.distance);
  c.zfar = 0.0;
  return c;
}

Camera framing_camera(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max, double aspect) {
  std::vector<glm::dvec3> corners;
  for (int k = 0; k < 8; ++k)
    corners.push_back(glm::dvec3(k & 1 ? bounds_max.x : bounds_min.x, k & 2 ? bounds_max.y : bounds_min.y,
                                 k & 4 ? bounds_max.z : bounds_min.z));
  return framing_camera(corners, aspect);
}

std::vector<glm::dvec3> framing_points(const Scene& scene) {
  std::vector<glm::dvec3> points;
  points.reserve(scene.vertex_count());
  for (const Primitive& p : scene.primitives) {
    if (p.instances.empty())
      for (const glm::vec3& v : p.positions) points.push_back(glm::dvec3(v));
    for (size_t i = 0; i < p.instances.size(); ++i)  // instanced: each instance's box corners, as the bounds take
      for (const glm::dvec3& v : instance_box_corners(p, i)) points.push_back(v);
  }
  return points;
}

Camera framing_camera(const Scene& scene, double aspect) { return framing_camera(framing_points(scene), aspect); }

}  // namespace vkphong
