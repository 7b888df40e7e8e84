// libg3x's GL state and its frame (g3x_window.c: MainStart, g3x_DrawDisplay), drawn the same
// way in a window and headless.

#include <epoxy/gl.h>
// GLU after epoxy.
#include <GL/glu.h>

#include "runtime.h"

namespace illum::g3x {

// libg3x's GL state at start-up (g3x_window.c, MainStart): LIGHT0, depth test, NORMALIZE, the
// light's colours, a white initial material of shininess 0; no glLightModel (GL's defaults).
void initialState() {
  // 6d re-places the light from its spherical coordinates here (a g3x_SetLightPosition made in
  // main() is lost), before sending its colours.
  if (compat6d()) g3x_SetLightSpheric(state().light.theta, state().light.phi, state().light.dist);
  const G3Xlight& l = state().light;
  glClearColor(0, 0, 0, 0);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_AMBIENT, &l.ambi.r);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, &l.diff.r);
  glLightfv(GL_LIGHT0, GL_SPECULAR, &l.spec.r);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &l.ambi.r);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &l.diff.r);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &l.spec.r);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
}

// One frame of libg3x's g3x_DrawDisplay into the current framebuffer's drawing area.
void drawFrame() {
  G3xState& s = state();
  glViewport(0, 0, s.width, s.height);
  glClearColor(static_cast<float>(s.bkg), static_cast<float>(s.bkg), static_cast<float>(s.bkg),
               1.0f);
  glEnable(GL_SCISSOR_TEST);  // clear the drawing area only, not the controls' strip
  glScissor(0, 0, s.width, s.height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  // libg3x's own calls, so the matrices are GLU's to the last bit: gluPerspective(fovy =
  // "near", w/h, zNear = "open", zFar = "far"), then gluLookAt(pos, tar, upv).
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(s.cam.near, static_cast<GLfloat>(s.width) / static_cast<GLfloat>(s.height),
                 s.cam.open,
                 s.cam.far);  // libg3x's reshape: (GLfloat)w/(GLfloat)h
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const G3Xpoint& eye = *s.cam.pos;
  const G3Xpoint& at = *s.cam.tar;
  gluLookAt(eye.x, eye.y, eye.z, at.x, at.y, at.z, s.cam.upv.x, s.cam.upv.y, s.cam.upv.z);
  glEnable(GL_LIGHTING);
  glPolygonMode(GL_FRONT_AND_BACK, s.fill ? GL_FILL : GL_LINE);
  const GLfloat pos[4] = {static_cast<float>(s.light.pos.x), static_cast<float>(s.light.pos.y),
                          static_cast<float>(s.light.pos.z), 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);  // positional, fixed in the world
  if (!compat6d()) {                       // 6d sent the colours once, in g3x_MainStart
    glLightfv(GL_LIGHT0, GL_AMBIENT, &s.light.ambi.r);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, &s.light.diff.r);
    glLightfv(GL_LIGHT0, GL_SPECULAR, &s.light.spec.r);
  }
  if (s.courseModel) courseBegin();
  if (s.axes) g3x_Repere();  // Ctrl+r: 6e's axes at the target
  glPushMatrix();
  if (s.evts) s.evts();
  if (s.draw) s.draw();
  glPopMatrix();
  if (s.courseModel) courseEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

}  // namespace illum::g3x
