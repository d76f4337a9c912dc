#include "shading/auto_triangle_terms.h"

#include <algorithm>
#include <cmath>

#include "util/math_constants.h"

namespace vkphong {
namespace {

constexpr double kHalfPiAngle = 0.5 * kPi;
constexpr double kUnboundedCone = 4.0;  // a half angle past pi/2: the directions may be anything
// How often a triangle whose cones' bound spans the threshold is split in four
// (up to 85 bounds for one triangle and light): large faces seen or lit from
// close by, whose cones are wide, are few in a scene.
constexpr int kHighlightSplitDepth = 3;
// The terminator's fade (reference/lighting.h terminator_fade): smoothstep(0, 0.01, N.L).
double terminator_fade_of(double n_dot_l) {
  const double t = std::clamp(n_dot_l / 0.01, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double angle_of(const glm::dvec3& unit_a, const glm::dvec3& unit_b) {
  return std::acos(std::clamp(glm::dot(unit_a, unit_b), -1.0, 1.0));
}

double largest_pair_angle(const glm::dvec3 u[3]) {
  return std::max({angle_of(u[0], u[1]), angle_of(u[1], u[2]), angle_of(u[0], u[2])});
}

// A cone holding three unit directions, and the largest angle between two of them.
DirectionCone cone_of_units(const glm::dvec3 u[3]) {
  DirectionCone k;
  const glm::dvec3 s = u[0] + u[1] + u[2];
  const double len = glm::length(s);
  if (!(len > 1e-9)) return {k.axis, kUnboundedCone};
  k.axis = s / len;
  k.half_angle = std::max({angle_of(k.axis, u[0]), angle_of(k.axis, u[1]), angle_of(k.axis, u[2])}) + 1e-9;
  if (!(k.half_angle < kHalfPiAngle)) k.half_angle = kUnboundedCone;
  return k;
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0 ? v / len : glm::dvec3(0.0);
}

double largest_channel_of(const glm::dvec3& v) { return std::max({v.x, v.y, v.z}); }

// f(d), as reference/lighting.cpp attenuation() (not linked from this layer).
double light_falloff(const Light& light, double d) {
  if (light.type == LightType::Directional) return 1.0;
  const glm::dvec3& a = light.attenuation;
  double f = 1.0 / std::max(light.custom_attenuation ? a.x + a.y * d + a.z * d * d : d * d, 1e-12);
  if (!light.custom_attenuation && light.range > 0.0) {
    const double r = d / light.range, window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
    f *= window * window;
  }
  return f;
}

// One light over the triangle: L's cone and largest turn, attenuation's bounds.
struct LightOverTriangle {
  DirectionCone L;
  double turn = 0, falloff_high = 1, falloff_low = 1;
};

LightOverTriangle light_over(const Light& light, const glm::dvec3 P[3]) {
  LightOverTriangle o;
  if (light.type == LightType::Directional) {
    o.L = {unit_or_zero(-light.direction), 0.0};
    return o;
  }
  glm::dvec3 u[3];
  for (int k = 0; k < 3; ++k) u[k] = unit_or_zero(light.position - P[k]);
  o.L = cone_of_units(u);
  o.turn = largest_pair_angle(u);
  const glm::dvec3 c = (P[0] + P[1] + P[2]) / 3.0;
  const double r = std::max({glm::distance(P[0], c), glm::distance(P[1], c), glm::distance(P[2], c)});
  const double d = glm::distance(light.position, c);
  o.falloff_high = light_falloff(light, std::max(d - r, 0.0));  // every law is nonincreasing in d
  o.falloff_low = light.type == LightType::Spot ? 0.0 : light_falloff(light, d + r);  // a spot's cone: down to 0
  return o;
}

// The light's highlight at one point (reference/lighting.h shade()'s specular,
// the spot factor taken as 1), per channel.
glm::dvec3 highlight_at(const Material& m, SpecularModel model, const Light& light, const glm::dvec4& eye,
                        const glm::dvec3& P, const glm::dvec3& N) {
  const glm::dvec3 n = unit_or_zero(N);
  const glm::dvec3 L = light.type == LightType::Directional ? unit_or_zero(-light.direction) : unit_or_zero(light.position - P);
  const double nl = glm::dot(n, L);
  if (!(nl > 0)) return glm::dvec3(0.0);
  const glm::dvec3 V = unit_or_zero(glm::dvec3(eye) - eye.w * P);
  double c;
  if (model == SpecularModel::Phong) {
    c = glm::dot(2.0 * nl * n - L, V);
  } else {
    const glm::dvec3 h = L + V;
    c = glm::length(h) > 1e-12 ? glm::dot(n, glm::normalize(h)) : 0.0;
  }
  const double lobe = c > 0 ? std::pow(c, m.shininess) : 0.0;
  const glm::dvec3 w = m.schlick_weight ? m.specular + (1.0 - m.specular) * std::pow(1.0 - nl, 5.0) : m.specular;
  const double d = light.type == LightType::Directional ? 0.0 : glm::distance(light.position, P);
  return light.intensity * w * (light_falloff(light, d) * lobe * terminator_fade_of(nl));
}

// What a light's highlight does over a (part of a) triangle: bounds on it per channel, or seen.
struct HighlightSpan {
  glm::dvec3 low{1e300}, high{0.0};
  bool seen = false;
};

bool spans_visibly(const glm::dvec3& low, const glm::dvec3& high) {
  return !(largest_channel_of(high - low) <= kInvisibleHighlightSpread);  // (a NaN counts as seen)
}

// The highlight over the triangle P with vertex normals N: seen where its
// values at the corners already differ by more than the threshold (a real
// variation), else bounded by the cones (highlight_range); where the bounds
// span more, the triangle is split in four at its edges' midpoints (each part's
// N, L and V lie in the part's cones: positive combinations of its corners')
// down to `depth`, and the parts' bounds joined. Seen where they still span more.
// The cones of a whole triangle, when its caller has them already.
struct TriangleCones {
  const LightOverTriangle& light;
  DirectionCone N, V;
};

HighlightSpan highlight_span(const Material& m, SpecularModel model, const Light& light, const glm::dvec4& eye,
                             const glm::dvec3 P[3], const glm::dvec3 N[3], int depth,
                             const TriangleCones* known = nullptr) {
  HighlightSpan r;
  glm::dvec3 at_low(1e300), at_high(0.0);
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 h = highlight_at(m, model, light, eye, P[k], N[k]);
    at_low = glm::min(at_low, h), at_high = glm::max(at_high, h);
  }
  if (spans_visibly(at_low, at_high)) return {at_low, at_high, true};
  const LightOverTriangle o = known ? known->light : light_over(light, P);
  const DirectionCone Nc = known ? known->N : cone_of_directions(N[0], N[1], N[2]);
  const DirectionCone Vc = known ? known->V
                                 : cone_of_directions(glm::dvec3(eye) - eye.w * P[0], glm::dvec3(eye) - eye.w * P[1],
                                                      glm::dvec3(eye) - eye.w * P[2]);
  const HighlightRange b = highlight_range(Nc, o.L, Vc, model, m.shininess);
  // Schlick's W lies between ks and 1 per channel; plain ks otherwise.
  const glm::dvec3 w_high = m.schlick_weight ? glm::max(m.specular, glm::dvec3(1.0)) : m.specular;
  const glm::dvec3 w_low = m.schlick_weight ? glm::min(m.specular, glm::dvec3(1.0)) : m.specular;
  r.low = light.intensity * w_low * (o.falloff_low * b.low);
  r.high = light.intensity * w_high * (o.falloff_high * b.high);
  if (!spans_visibly(r.low, r.high)) return r;
  if (depth == 0) return {r.low, r.high, true};
  const glm::dvec3 Pm[3] = {0.5 * (P[0] + P[1]), 0.5 * (P[1] + P[2]), 0.5 * (P[2] + P[0])};
  const glm::dvec3 Nm[3] = {unit_or_zero(N[0]) + unit_or_zero(N[1]), unit_or_zero(N[1]) + unit_or_zero(N[2]),
                            unit_or_zero(N[2]) + unit_or_zero(N[0])};
  const glm::dvec3 parts[4][2][3] = {{{P[0], Pm[0], Pm[2]}, {N[0], Nm[0], Nm[2]}},
                                     {{Pm[0], P[1], Pm[1]}, {Nm[0], N[1], Nm[1]}},
                                     {{Pm[2], Pm[1], P[2]}, {Nm[2], Nm[1], N[2]}},
                                     {{Pm[0], Pm[1], Pm[2]}, {Nm[0], Nm[1], Nm[2]}}};
  HighlightSpan joined;
  for (const auto& part : parts) {
    const HighlightSpan s = highlight_span(m, model, light, eye, part[0], part[1], depth - 1);
    if (s.seen) return s;
    joined.low = glm::min(joined.low, s.low), joined.high = glm::max(joined.high, s.high);
  }
  joined.seen = spans_visibly(joined.low, joined.high);
  return joined;
}

// Whether N.L > 0 can hold somewhere for normals in N and L in its cone.
bool can_face(const DirectionCone& N, const DirectionCone& L) {
  return N.half_angle >= kHalfPiAngle || L.half_angle >= kHalfPiAngle ||
         angle_of(N.axis, L.axis) - N.half_angle - L.half_angle < kHalfPiAngle;
}

}  // namespace

DirectionCone cone_of_directions(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 u[3] = {unit_or_zero(a), unit_or_zero(b), unit_or_zero(c)};
  return cone_of_units(u);
}

HighlightRange highlight_range(const DirectionCone& N, const DirectionCone& L, const DirectionCone& V,
                               SpecularModel model, double n) {
  if (N.half_angle >= kHalfPiAngle || L.half_angle >= kHalfPiAngle || V.half_angle >= kHalfPiAngle) return {0, 1};
  const double nl = angle_of(N.axis, L.axis);
  if (nl - N.half_angle - L.half_angle >= kHalfPiAngle) return {0, 0};  // N.L <= 0 everywhere: no highlight
  // N.L's range, and so the fade's (nondecreasing in N.L): one value on a flat face under a directional light.
  const double fade_low = terminator_fade_of(std::cos(std::min(kPi, nl + N.half_angle + L.half_angle)));
  const double fade_high = terminator_fade_of(std::cos(std::max(0.0, nl - N.half_angle - L.half_angle)));
  double base, turn;  // the angle between R and V (or N and H) at the cones' axes, and how far it can move
  if (model == SpecularModel::Phong) {
    // R = reflect(-L, N) is an isometry in L and turns by at most 2 delta when N turns by delta.
    const glm::dvec3 r0 = 2.0 * glm::dot(N.axis, L.axis) * N.axis - L.axis;
    base = angle_of(unit_or_zero(r0), V.axis);
    turn = 2.0 * N.half_angle + L.half_angle + V.half_angle;
  } else {
    // H = (L + V)/|L + V| turns by at most (|dL| + |dV|) / (2 cos(alpha/2)), alpha = angle(L, V).
    const double alpha_max = angle_of(L.axis, V.axis) + L.half_angle + V.half_angle;
    const glm::dvec3 h = L.axis + V.axis;
    if (!(alpha_max < kPi - 1e-3) || !(glm::length(h) > 1e-9)) return {0, 1};
    base = angle_of(N.axis, glm::normalize(h));
    turn = N.half_angle + (L.half_angle + V.half_angle) / (2.0 * std::cos(0.5 * alpha_max));
  }
  const auto lobe = [n](double angle) { return angle < kHalfPiAngle ? std::pow(std::cos(angle), n) : 0.0; };
  HighlightRange r;
  r.high = (base - turn > 0 ? lobe(base - turn) : 1.0) * fade_high;
  r.low = lobe(base + turn) * fade_low;
  return r;
}

double TriangleTerms::phi() const {
  // The fitted constants were fitted with phi = the normal's turn on spheres
  // whose lights' and view's turns across a triangle were at most about the
  // normal's: those are inside the constants, and a light's or the view's turn
  // takes phi's place only where it exceeds that (a flat face). Where a
  // highlight is seen, half the view's turn is added as before.
  const double diffuse = std::max(normal_turn, diffuse_turn);
  if (!highlight_seen) return diffuse;
  return std::max({normal_turn + 0.5 * view_turn, 0.5 * (view_turn + highlight_light_turn), diffuse});
}

TriangleTerms triangle_terms(const Material& m, const std::vector<Light>& lights, const glm::dvec4& eye,
                             const AutoLighting& lighting, const glm::dvec3 P[3], const glm::dvec3 N[3]) {
  TriangleTerms t;
  const glm::dvec3 n[3] = {unit_or_zero(N[0]), unit_or_zero(N[1]), unit_or_zero(N[2])};
  t.normal_turn = largest_pair_angle(n);
  glm::dvec3 v[3];
  for (int k = 0; k < 3; ++k) v[k] = unit_or_zero(glm::dvec3(eye) - eye.w * P[k]);
  t.view_turn = eye.w == 0 ? 0 : largest_pair_angle(v);
  if (!m.lit || m.unlit) return t;  // emission and ambient: nothing turns
  // The model it is shaded with (reference/lighting.h effective_specular_model).
  const SpecularModel model = m.specular_model == SpecularModel::None ? SpecularModel::None
                                                                      : lighting.specular.value_or(m.specular_model);
  const bool has_highlight = model != SpecularModel::None && largest_channel_of(m.specular) > 0;
  // Its transmitted lobe, or an environment's reflection, can sit anywhere: as a highlight seen.
  t.highlight_seen = (has_highlight && lighting.environment) || largest_channel_of(m.transmission) > 0;
  const DirectionCone front = cone_of_units(n), back = {-front.axis, front.half_angle};
  const DirectionCone V = cone_of_units(v);
  const double kd = largest_channel_of(m.diffuse);
  double weight_sum = 0, weighted_turn = 0;
  for (const Light& light : lights) {
    const LightOverTriangle o = light_over(light, P);
    const bool faces = can_face(front, o.L) || (m.double_sided && can_face(back, o.L));
    if (!faces) continue;
    const double diffuse = kd * largest_channel_of(light.intensity) * o.falloff_high;
    const double falloff_spread = o.falloff_high > 0 ? 1.0 - o.falloff_low / o.falloff_high : 0.0;
    weight_sum += diffuse;
    weighted_turn += diffuse * (o.turn + falloff_spread);
    if (!has_highlight) continue;
    if (t.highlight_seen && o.turn <= t.highlight_light_turn) continue;  // already counted as much
    const TriangleCones front_cones{o, front, V}, back_cones{o, back, V};
    bool seen = highlight_span(m, model, light, eye, P, n, kHighlightSplitDepth, &front_cones).seen;
    if (!seen && m.double_sided) {
      const glm::dvec3 flipped[3] = {-n[0], -n[1], -n[2]};
      seen = highlight_span(m, model, light, eye, P, flipped, kHighlightSplitDepth, &back_cones).seen;
    }
    if (seen) {
      t.highlight_seen = true;
      t.highlight_light_turn = std::max(t.highlight_light_turn, o.turn);
    }
  }
  t.diffuse_turn = weight_sum > 0 ? weighted_turn / weight_sum : 0.0;
  return t;
}

}  // namespace vkphong
