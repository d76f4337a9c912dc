#include "scene/gltf_cameras.h"

#include <cmath>
#include <string>

#include "util/error.h"

namespace vkphong {

glm::dmat4 without_scale(glm::dmat4 m) {
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 axis(m[c]);
    double len = glm::length(axis);
    if (len > 0.0) m[c] = glm::dvec4(axis / len, 0.0);
  }
  return m;
}

Camera convert_camera(const tinygltf::Camera& src, int index) {
  const std::string where = "cameras[" + std::to_string(index) + "]";
  Camera c;
  c.name = src.name.empty() ? where : src.name;
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(ErrorKind::Input, where + "." + what + ": must be positive and finite");
  };
  if (src.type == "perspective") {
    const auto& p = src.perspective;
    c.projection = Camera::Projection::Perspective;
    positive(p.yfov, "perspective.yfov");
    if (p.yfov >= M_PI) fail(ErrorKind::Input, where + ".perspective.yfov: must be below pi");
    positive(p.znear, "perspective.znear");
    if (p.aspectRatio != 0.0) positive(p.aspectRatio, "perspective.aspectRatio");
    if (p.zfar != 0.0 && !(p.zfar > p.znear)) fail(ErrorKind::Input, where + ".perspective.zfar: must exceed znear");
    c.yfov = p.yfov;
    c.aspect_ratio = p.aspectRatio;
    c.znear = p.znear;
    c.zfar = p.zfar;
  } else if (src.type == "orthographic") {
    const auto& o = src.orthographic;
    c.projection = Camera::Projection::Orthographic;
    positive(std::abs(o.xmag), "orthographic.xmag");
    positive(std::abs(o.ymag), "orthographic.ymag");
    if (!(o.znear >= 0.0) || !(o.zfar > o.znear) || !std::isfinite(o.zfar))
      fail(ErrorKind::Input, where + ".orthographic: need 0 <= znear < zfar");
    c.xmag = std::abs(o.xmag);
    c.ymag = std::abs(o.ymag);
    c.znear = o.znear;
    c.zfar = o.zfar;
  } else {
    fail(ErrorKind::Input, where + ".type: unknown value \"" + src.type + "\" (perspective, orthographic)");
  }
  return c;
}

}  // namespace vkphong
