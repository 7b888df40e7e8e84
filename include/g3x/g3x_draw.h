/* g3x_draw.h -- libg3x's drawing helpers; the GLUT shapes are in g3x_glut.h. */
#ifndef G3X_DRAW_H
#define G3X_DRAW_H

#include "g3x_colors.h"
#include "g3x_geom.h"
#include "g3x_glut.h"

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

#ifdef __cplusplus
}
#endif
#endif
