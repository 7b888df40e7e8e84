/* The freeglut cross-check's second scene (tests/cli/g3x_freeglut.sh): libg3x 6e's
   three-argument camera about a target, a light placed with g3x_SetLightSpheric, coloured
   light set before g3x_MainStart, a grey background, another projection, a parametric sphere
   drawn with glBegin/glNormal/glVertex as the course's exercises draw it, non-uniform scaling
   (GL_NORMALIZE) and a blended, half-transparent GLUT sphere. The libg3x side is
   programs/ffscene2.c; the reference side computes the camera and the light with libg3x's
   formulas itself (below), from docs/libg3x.md §1.2-1.3. */
#define FF_W 400
#define FF_H 300
#define FF_PI 3.14159265358979323846
#define FF_FOVY 30.
#define FF_ZNEAR 0.5
#define FF_ZFAR 50.
#define FF_TX 0.5
#define FF_TY (-0.3)
#define FF_TZ 0.2
#define FF_THETA (0.6 * FF_PI)
#define FF_PHI (0.15 * FF_PI)
#define FF_DIST 8.
#define FF_LTHETA (-0.2 * FF_PI)
#define FF_LPHI (0.3 * FF_PI)
#define FF_LDIST 12.
#define FF_BKG 0.25f
/* 6e: the eye is target + dist (cos θ cos φ, sin θ cos φ, sin φ); the light is about the
   origin. */
#define FF_EYE                                                                                  \
  {                                                                                             \
    FF_TX + FF_DIST *cos(FF_THETA) * cos(FF_PHI), FF_TY + FF_DIST *sin(FF_THETA) * cos(FF_PHI), \
        FF_TZ + FF_DIST *sin(FF_PHI)                                                            \
  }
#define FF_TARGET \
  { FF_TX, FF_TY, FF_TZ }
#define FF_UP \
  { 0., 0., cos(FF_PHI) > 0. ? 1. : -1. }
#define FF_LIGHT                                                                      \
  {                                                                                   \
    FF_LDIST *cos(FF_LTHETA) * cos(FF_LPHI), FF_LDIST *sin(FF_LTHETA) * cos(FF_LPHI), \
        FF_LDIST *sin(FF_LPHI)                                                        \
  }
#define FF_LIGHT_AMBIENT \
  { 0.5f, 0.5f, 0.5f, 0.f }
#define FF_LIGHT_DIFFUSE \
  { 1.f, 0.9f, 0.8f, 0.f }
#define FF_LIGHT_SPECULAR \
  { 0.8f, 0.8f, 1.f, 0.f }

/* A parametric unit sphere, n x p quads, normal = position (the course's canonical shape). */
static void ff_param_sphere(int n, int p) {
  int i, j, k;
  glBegin(GL_QUADS);
  for (i = 0; i < n; i++)
    for (j = 0; j < p; j++)
      for (k = 0; k < 4; k++) {
        const int di = (k == 1 || k == 2), dj = (k >= 2);
        const double t = 2. * FF_PI * (i + di) / n, f = -0.5 * FF_PI + FF_PI * (j + dj) / p;
        const double x = cos(t) * cos(f), y = sin(t) * cos(f), z = sin(f);
        glNormal3d(x, y, z);
        glVertex3d(x, y, z);
      }
  glEnd();
}

static void ff_scene(void) {
  const G3Xcolor cyan = {0.f, 1.f, 1.f, 1.f}, orange = {1.f, 0.5f, 0.f, 1.f},
                 white = {1.f, 1.f, 1.f, 1.f}, glass = {0.6f, 0.2f, 1.f, 0.5f};
  g3x_Material(cyan, 0.2f, 0.7f, 0.8f, 0.7f, 1.f);
  glPushMatrix();
  glTranslated(0., 0., 0.);
  glScaled(1.2, 1.2, 1.2);
  ff_param_sphere(36, 18);
  glPopMatrix();

  g3x_Material(orange, 0.3f, 0.6f, 0.5f, 0.3f, 1.f);
  glPushMatrix();
  glTranslated(1.6, 1.4, -0.4);
  glScaled(1.8, 0.6, 0.9); /* non-uniform: GL_NORMALIZE renormalises the normals */
  glutSolidCube(1.);
  glPopMatrix();

  g3x_Material(white, 0.1f, 0.8f, 1.f, 0.95f, 1.f);
  glPushMatrix();
  glTranslated(-1.2, 1.8, 0.3);
  glRotated(60., 0., 1., 0.);
  glutSolidTorus(0.2, 0.6, 16, 40);
  glPopMatrix();

  /* Half-transparent, drawn last, blended over what is behind it. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  g3x_Material(glass, 0.2f, 0.6f, 0.6f, 0.5f, 0.5f);
  glPushMatrix();
  glTranslated(0.9, -1.2, 0.6);
  glutSolidSphere(0.8, 32, 16);
  glPopMatrix();
  glDisable(GL_BLEND);
}
