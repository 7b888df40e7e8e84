// Ray/unit-sphere and ray/triangle intersections in double precision (illum/intersect.h).

#include "illum/intersect.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

namespace illum {

double unitSphereHit(const glm::dvec3& o, const glm::dvec3& d, double tnear, double tfar) {
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  // Discriminant as |d|²(1 - |o⊥|²) with o⊥ the part of o across d: far less cancellation
  // than b² - a(|o|² - 1) when the sphere is small and far away.
  const glm::dvec3 perp = o - (b / a) * d;
  const double disc = a * (1.0 - glm::dot(perp, perp));
  if (disc < 0.0) return -1.0;
  const double s = std::sqrt(disc);
  // Stable roots: q = -(b + sign(b) s), t0 = q / a, t1 = c / q.
  const double c = glm::dot(o, o) - 1.0;
  const double q = -(b + (b >= 0.0 ? s : -s));
  double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > tnear && t0 <= tfar) return t0;
  if (t1 > tnear && t1 <= tfar) return t1;
  return -1.0;
}

bool triangleHit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& p0,
                 const glm::dvec3& p1, const glm::dvec3& p2, double tnear, double tfar, double& t,
                 double& u, double& v) {
  // Möller & Trumbore, "Fast, minimum storage ray-triangle intersection" (1997).
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0 || !std::isfinite(det)) return false;  // parallel to the plane, or degenerate
  const double inv = 1.0 / det;
  const glm::dvec3 s = o - p0;
  u = glm::dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const glm::dvec3 q = glm::cross(s, e1);
  v = glm::dot(d, q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  t = glm::dot(e2, q) * inv;
  return t > tnear && t <= tfar;
}

}  // namespace illum
