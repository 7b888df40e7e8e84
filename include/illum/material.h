#pragma once
// Materials of the course model: a colour and the coefficients {ambi, diff, spec, shine,
// alpha} in [0,1] (docs/model.md §2, §4), plus the ray-traced coefficients of model.md §8.

#include <glm/vec3.hpp>
#include <string>

#include "illum/texture.h"

namespace illum {

/// A surface material. Defaults are those of the scene format (docs/scene-format.md).
struct Material {
  glm::vec3 color{1.0f, 0.0f, 0.0f};  ///< Col^Ω, the object's colour (default red, model.md §8)
  float ambi = 0.1f;                  ///< ambient coefficient in [0,1] (default 0.1)
  float diff = 0.5f;                  ///< diffuse (Lambert) coefficient in [0,1] (default 0.5)
  float spec = 0.5f;                  ///< specular coefficient in [0,1] (default 0.5)
  float shine = 0.8f;         ///< shininess in [0,1]; course exponent 1/(1-shine) (default 0.8)
  float alpha = 0.0f;         ///< libg3x's pseudo-transparency, 0 = opaque (default 0)
  float reflection = 0.0f;    ///< kr, mirror weight for the ray tracer (default 0)
  float transparency = 0.0f;  ///< kt, refraction weight for the ray tracer (default 0)
  float ior = 1.0f;           ///< index of refraction (default 1)
  bool fresnel = false;       ///< Schlick-weight kr and kt by the angle (default off)
  // Surface detail (ray tracer):
  Texture texture;         ///< multiplies `color` at the point's uv (default none)
  Texture bump;            ///< height field perturbing the normal (default none)
  float bumpScale = 1.0f;  ///< height units per unit of uv (default 1)
  Texture normalMap;       ///< tangent-space normals, RGB = (n + 1)/2 (default none)

  /// True when the material has a texture, a bump or a normal map.
  bool hasDetail() const { return texture.present() || bump.present() || normalMap.present(); }

  Material() = default;
  /// libg3x-style constructor, as g3x_Material(col, ambi, diff, spec, shine, alpha).
  Material(glm::vec3 col, float ambi, float diff, float spec, float shine, float alpha = 0.0f)
      : color(col), ambi(ambi), diff(diff), spec(spec), shine(shine), alpha(alpha) {}
};

/// The OpenGL material libg3x's g3x_Material sets (model.md §3): ambient = ambi·col,
/// diffuse = diff·col, specular = spec·col, shininess = 128·shine, alpha on every colour.
struct GlMaterial {
  glm::vec3 ambient, diffuse, specular;
  float shininess;
  float alpha;
};

/// g3x_Material's mapping of a course material to glMaterial values.
GlMaterial toGlMaterial(const Material& m);

}  // namespace illum
