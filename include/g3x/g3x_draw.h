/* g3x_draw.h -- libg3x's drawing helpers and the GLUT shapes, drawn without a GLUT window. */
#ifndef G3X_DRAW_H
#define G3X_DRAW_H

#include "g3x_colors.h"
#include "g3x_geom.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An arrow along +z at the current origin: a cylinder of radius r and length 0.8h, a cone of
   radius 4r and height 0.2h, with g3x_Material(col, .2, .8, 0, 0, 0). */
void g3x_Arrow(double r, double h, G3Xcolor col);
/* The same arrow from O along V. */
void g3x_ArrowVect(G3Xpoint O, G3Xvector V, double r, double h, G3Xcolor col);
/* The axes at the camera's target (6e). */
void g3x_Repere(void);

/* The GLUT shapes (freeglut's signatures), centred on the current origin, with normals. */
void glutSolidSphere(double radius, int slices, int stacks);
void glutWireSphere(double radius, int slices, int stacks);
void glutSolidCube(double size);
void glutWireCube(double size);
void glutSolidCone(double base, double height, int slices, int stacks);
void glutWireCone(double base, double height, int slices, int stacks);
void glutSolidTorus(double innerRadius, double outerRadius, int sides, int rings);
void glutWireTorus(double innerRadius, double outerRadius, int sides, int rings);
void glutSolidCylinder(double radius, double height, int slices, int stacks);
void glutWireCylinder(double radius, double height, int slices, int stacks);
/* A teapot after the Utah teapot, placed as GLUT's (Y up, `size` its scale). Its lid, rim
   and body follow the classic profile; handle and spout are approximations. */
void glutSolidTeapot(double size);
void glutWireTeapot(double size);

#ifdef __cplusplus
}
#endif
#endif
