/* g3x_camlight.h -- libg3x's camera and light (docs/libg3x.md §1.2, §1.3). */
#ifndef G3X_CAMLIGHT_H
#define G3X_CAMLIGHT_H

#include "g3x_colors.h"
#include "g3x_geom.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The camera: position and target by pointer (6d), up vector, spherical coordinates, and the
   projection as g3x_SetPerspective stores it (near = fovy in degrees, far, open = zNear). */
typedef struct {
  G3Xpoint* pos;
  G3Xpoint* tar;
  G3Xvector upv;
  double theta, phi, dist;
  double near, far, open;
} G3Xcamera;

/* The light: position, spherical coordinates, three colours, the x/y/z key steps. */
typedef struct {
  G3Xpoint pos;
  double theta, phi, dist;
  G3Xcolor ambi, diff, spec;
  double dx, dy, dz;
} G3Xlight;

/* gluPerspective(fovy = near degrees, aspect, zNear = open, zFar = far): libg3x's real
   argument meaning despite the names; the course calls g3x_SetPerspective(40., 100., 1.). */
void g3x_SetPerspective(double near, double far, double open);
/* 6d: position dist·(cosθcosφ, sinθcosφ, sinφ) about the ORIGIN, aiming at `target`. */
void g3x_SetCameraSpheric4(double theta, double phi, double dist, G3Xpoint target);
/* 6e: position target + dist·(cosθcosφ, sinθcosφ, sinφ), the current target kept. */
void g3x_SetCameraSpheric3(double theta, double phi, double dist);
/* g3x_SetCameraSpheric(θ, φ, d) (6e) or g3x_SetCameraSpheric(θ, φ, d, target) (6d). The
   macro counts its arguments; a compound literal target such as (G3Xpoint){0,0,0} reaches it
   as three (the preprocessor splits at the braces' commas), hence the 4-argument form for 4,
   5 or 6 pieces. */
#define G3X_CAMSPH_PICK_(_1, _2, _3, _4, _5, _6, name, ...) name
#define g3x_SetCameraSpheric(...)                                             \
  G3X_CAMSPH_PICK_(__VA_ARGS__, g3x_SetCameraSpheric4, g3x_SetCameraSpheric4, \
                   g3x_SetCameraSpheric4, g3x_SetCameraSpheric3, , , )        \
  (__VA_ARGS__)
/* Places the camera at pos, aiming at tar (libg3x: dist = |pos|, φ = asin(z/dist)). */
void g3x_SetCameraCartesian(G3Xpoint pos, G3Xpoint tar);
void g3x_SetCameraTheta(double theta);
void g3x_SetCameraPhi(double phi);
void g3x_SetCameraDist(double dist);
void g3x_SetCameraTar(G3Xpoint tar);
/* Attaches the camera's position and target to points of the program (6d). */
void g3x_SetCameraTracking(G3Xpoint* pos, G3Xpoint* tar);
G3Xcamera* g3x_GetCamera(void);
double g3x_GetCameraDist(void);

/* The light about the origin: dist·(cosθcosφ, sinθcosφ, sinφ). */
void g3x_SetLightSpheric(double theta, double phi, double dist);
void g3x_SetLightCartesian(G3Xpoint pos);
/* Moves the light; θ, φ and dist are not updated (as libg3x). */
void g3x_SetLightPosition(double x, double y, double z);
/* The light's colours, stored with alpha 0. */
void g3x_SetLightAmbient(double r, double g, double b);
void g3x_SetLightDiffuse(double r, double g, double b);
void g3x_SetLightSpecular(double r, double g, double b);
/* The steps of the x/X, y/Y, z/Z keys (default 0.125). */
void g3x_SetSpotSteps(double dx, double dy, double dz);
G3Xlight* g3x_GetLight(void);

#ifdef __cplusplus
}
#endif
#endif
