#pragma once
// Exact ray intersections shared by the renderers and picking: the unit sphere (every sphere is
// one under its transform) and a triangle.

#include <glm/vec3.hpp>

namespace illum {

/// The ray o + t·d (d not necessarily unit) against the unit sphere at the origin, in double
/// precision: the nearest root in (tnear, tfar], or a negative value when there is none.
double unitSphereHit(const glm::dvec3& o, const glm::dvec3& d, double tnear, double tfar);

/// The ray o + t·d against the triangle (p0, p1, p2) (Möller–Trumbore, double precision):
/// true with t and the barycentric (u, v) of the hit (p = (1−u−v)·p0 + u·p1 + v·p2) when it
/// meets the triangle, edges included, with t in (tnear, tfar].
bool triangleHit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& p0,
                 const glm::dvec3& p1, const glm::dvec3& p2, double tnear, double tfar, double& t,
                 double& u, double& v);

}  // namespace illum
