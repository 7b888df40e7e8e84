#pragma once
// Textures for the ray tracer: an image (read by io/image_file.h) or a procedural pattern, sampled
// at uv coordinates. (0,0) is the image's bottom-left corner and uv repeat outside [0,1], as in
// OpenGL. Values are used as they are (no gamma), like every colour in illum.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>

#include "illum/image.h"

namespace illum {

/// A colour or height source over uv space.
struct Texture {
  enum class Kind {
    None,     ///< no texture
    Image,    ///< an image file, bilinear, repeating
    Checker,  ///< squares of two colours, `scale` per unit of uv
    Waves,    ///< the height sin(2π f u)·sin(2π f v) (bump maps), f = `scale`
  };
  Kind kind = Kind::None;
  std::shared_ptr<const Image> image;    ///< Kind::Image: linear floats in [0,1]
  std::string path;                      ///< where the image came from (messages)
  float scale = 8.0f;                    ///< squares or waves per unit of uv (default 8)
  glm::vec3 colorA{1.0f}, colorB{0.0f};  ///< the checker's two colours (default white, black)

  bool present() const { return kind != Kind::None; }
  /// The colour at uv.
  glm::vec3 sample(glm::vec2 uv) const;
  /// The height at uv: the colour's mean for images and checkers, the waves' value otherwise.
  float height(glm::vec2 uv) const;
  /// ∂height/∂u and ∂height/∂v by central differences one texel apart (1/1024 of uv for
  /// procedural patterns).
  glm::vec2 heightGradient(glm::vec2 uv) const;
};

}  // namespace illum
