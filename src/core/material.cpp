// g3x_Material's glMaterial mapping (libg3x g3x_colors.c; model.md §3).

#include "illum/material.h"

namespace illum {

GlMaterial toGlMaterial(const Material& m) {
  return GlMaterial{m.ambi * m.color, m.diff * m.color, m.spec * m.color, 128.0f * m.shine,
                    m.alpha};
}

}  // namespace illum
