#pragma once
// Geometric optics of the ray tracer (docs/model.md §5, docs/raytracing.md): mirror and
// refracted directions (Snell's law, total internal reflection), Schlick's Fresnel
// approximation, and leaving a surface robustly. Shared by every intersection backend.

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace illum {

/// Mirror direction of the incoming unit direction d about the unit normal N.
inline glm::vec3 mirrorDirection(glm::vec3 d, glm::vec3 N) { return d - 2.0f * glm::dot(d, N) * N; }

/// Refracted unit direction of d through a surface of unit normal N facing d (dot(d,N) < 0),
/// with eta = n_from / n_to (Snell: n_from sinθi = n_to sinθt). Returns false under total
/// internal reflection (sin²θt > 1), leaving t untouched.
inline bool refractDirection(glm::vec3 d, glm::vec3 N, float eta, glm::vec3& t) {
  const float cosi = -glm::dot(d, N);
  const float k = 1.0f - eta * eta * (1.0f - cosi * cosi);
  if (k < 0.0f) return false;
  t = glm::normalize(eta * d + (eta * cosi - std::sqrt(k)) * N);
  return true;
}

/// Schlick's reflectance for a ray meeting, with unit normal N facing it, a surface between
/// indices n_from and n_to: R0 + (1 − R0)(1 − cosθ)^5, the cosine on the less dense side; 1
/// under total internal reflection.
inline float schlick(glm::vec3 d, glm::vec3 N, float nFrom, float nTo) {
  const float r0 = ((nFrom - nTo) / (nFrom + nTo)) * ((nFrom - nTo) / (nFrom + nTo));
  float c = -glm::dot(d, N);
  if (nFrom > nTo) {
    const float eta = nFrom / nTo, k = 1.0f - eta * eta * (1.0f - c * c);
    if (k < 0.0f) return 1.0f;
    c = std::sqrt(k);
  }
  return r0 + (1.0f - r0) * std::pow(1.0f - c, 5.0f);
}

/// The origin of a ray leaving the surface at P towards `dir`: P moved off the surface along
/// its geometric normal Ng, to the side the ray goes, by 64 ulps of P's largest coordinate.
/// Hit points are accurate to a few ulps of their own coordinates (barycentric for triangles,
/// reprojected for spheres), so the offset scales with the scene: no fixed epsilon.
inline glm::vec3 leaveSurface(glm::vec3 P, glm::vec3 Ng, glm::vec3 dir) {
  const float m = std::max({std::abs(P.x), std::abs(P.y), std::abs(P.z), 1e-30f});
  const float eps = 64.0f * std::numeric_limits<float>::epsilon() * m;
  return P + (glm::dot(dir, Ng) >= 0.0f ? eps : -eps) * Ng;
}

}  // namespace illum
