// g3x_Material's glMaterial mapping (libg3x g3x_colors.c; model.md §3).

#include "illum/material.h"

#include "illum/shading/shading.h"

namespace illum {

GlMaterial toGlMaterial(const Material& m) {
  return GlMaterial{m.ambi * m.color, m.diff * m.color, m.spec * m.color,
                    glsl::illum_gl_shininess(m.shine), m.alpha};
}

}  // namespace illum
