/* g3x_material.h -- g3x_Material, libg3x's glMaterial mapping (docs/model.md §3). */
#ifndef G3X_MATERIAL_H
#define G3X_MATERIAL_H

#include "g3x_colors.h"

#ifdef __cplusplus
extern "C" {
#endif

/* GL_AMBIENT = ambi·col, GL_DIFFUSE = diff·col, GL_SPECULAR = spec·col (alpha `alpha` in each),
   GL_SHININESS = 128·shine, front and back. With G3X_MODEL=course the same values feed the
   course model per pixel. */
void g3x_Material(G3Xcolor col, float ambi, float diff, float spec, float shine, float alpha);
/* glMaterialfv(face, pname, &col.r). */
void g3x_Materialfv(unsigned int face, unsigned int pname, G3Xcolor col);
/* glEnable(GL_LIGHTING) and alpha blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA). */
void g3x_Enable_Blend(void);

#ifdef __cplusplus
}
#endif
#endif
