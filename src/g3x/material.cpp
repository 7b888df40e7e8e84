// g3x_Material: libg3x's glMaterial mapping (g3x_colors.c; docs/model.md §3).

#include <epoxy/gl.h>

#include "illum/shading/shading.h"
#include "state.h"

extern "C" {

void g3x_Material(G3Xcolor col, float ambi, float diff, float spec, float shine, float alpha) {
  const GLfloat a[4] = {ambi * col.r, ambi * col.g, ambi * col.b, alpha};
  const GLfloat d[4] = {diff * col.r, diff * col.g, diff * col.b, alpha};
  const GLfloat s[4] = {spec * col.r, spec * col.g, spec * col.b, alpha};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, illum::glsl::illum_gl_shininess(shine));
  if (illum::g3x::state().courseModel) illum::g3x::courseMaterial(col, ambi, diff, spec, shine);
}

void g3x_Materialfv(unsigned int face, unsigned int pname, G3Xcolor col) {
  glMaterialfv(face, pname, &col.r);
}

void g3x_Enable_Blend(void) {
  glEnable(GL_LIGHTING);
  illum::g3x::state().lighting = true;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void g3x_glEnable(GLenum cap) {
  glEnable(cap);
  if (cap == GL_LIGHTING) illum::g3x::courseLighting(true);
}

void g3x_glDisable(GLenum cap) {
  glDisable(cap);
  if (cap == GL_LIGHTING) illum::g3x::courseLighting(false);
}

}  // extern "C"
