/* libg3x compatibility layer (illum): 4x4 homogeneous matrices (g3x_transfo.h, 6d/6e).
 * C99 header, usable from C and C++. G3Xhmat is column-major, like OpenGL: m can be passed
 * straight to glMultMatrixd / glLoadMatrixd. Layout of m:
 *   | 00 04 08 12 |
 *   | 01 05 09 13 |
 *   | 02 06 10 14 |
 *   | 03 07 11 15 |   */
#ifndef ILLUM_G3X_TRANSFO_H
#define ILLUM_G3X_TRANSFO_H

#include "g3x_geom.h"
#include "g3x_types.h"

/* index of element (row i, column j) in G3Xhmat.m, 6d names aij: column-major, aij = 4 j + i */
#ifndef a00
#define a00 0
#endif
#ifndef a10
#define a10 1
#endif
#ifndef a20
#define a20 2
#endif
#ifndef a30
#define a30 3
#endif
#ifndef a01
#define a01 4
#endif
#ifndef a11
#define a11 5
#endif
#ifndef a21
#define a21 6
#endif
#ifndef a31
#define a31 7
#endif
#ifndef a02
#define a02 8
#endif
#ifndef a12
#define a12 9
#endif
#ifndef a22
#define a22 10
#endif
#ifndef a32
#define a32 11
#endif
#ifndef a03
#define a03 12
#endif
#ifndef a13
#define a13 13
#endif
#ifndef a23
#define a23 14
#endif
#ifndef a33
#define a33 15
#endif

/* index of element (row i, column j) in G3Xhmat.m, 6e names cij: column-major, cij = 4 j + i */
#ifndef c00
#define c00 0
#endif
#ifndef c10
#define c10 1
#endif
#ifndef c20
#define c20 2
#endif
#ifndef c30
#define c30 3
#endif
#ifndef c01
#define c01 4
#endif
#ifndef c11
#define c11 5
#endif
#ifndef c21
#define c21 6
#endif
#ifndef c31
#define c31 7
#endif
#ifndef c02
#define c02 8
#endif
#ifndef c12
#define c12 9
#endif
#ifndef c22
#define c22 10
#endif
#ifndef c32
#define c32 11
#endif
#ifndef c03
#define c03 12
#endif
#ifndef c13
#define c13 13
#endif
#ifndef c23
#define c23 14
#endif
#ifndef c33
#define c33 15
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* a 4x4 homogeneous matrix, column-major: element (row i, column j) is m[4 j + i] */
typedef struct {
  double m[16];
} G3Xhmat;

/* --- standard transforms ----------------------------------------------------------------- */
/* the identity */
G3Xhmat g3x_Identity(void);
/* the translation by t */
G3Xhmat g3x_Translation1v(G3Xvector t);
/* the translation by (tx, ty, tz) */
G3Xhmat g3x_Translation3d(double tx, double ty, double tz);
/* the scaling (homothety) by h.x, h.y, h.z along the axes */
G3Xhmat g3x_Homothetie1v(G3Xvector h);
/* the scaling (homothety) by hx, hy, hz along the axes */
G3Xhmat g3x_Homothetie3d(double hx, double hy, double hz);
/* the rotation by a_radians about the x axis (counter-clockwise seen from +x, as glRotate) */
G3Xhmat g3x_RotationX(double a_radians);
/* the rotation by a_radians about the y axis (counter-clockwise seen from +y, as glRotate) */
G3Xhmat g3x_RotationY(double a_radians);
/* the rotation by a_radians about the z axis (counter-clockwise seen from +z, as glRotate) */
G3Xhmat g3x_RotationZ(double a_radians);

/* --- products, inverse, output ----------------------------------------------------------- */
/* A V for a vector: the upper 3x3 part only, no translation */
G3Xvector g3x_Mat_x_Vector(G3Xhmat A, G3Xvector V);
/* A P for a point: with the translation (the last row is ignored: no division by w) */
G3Xpoint g3x_Mat_x_Point(G3Xhmat A, G3Xpoint P);
/* A (x, y, z, delta): delta = 1 for a point, 0 for a vector (last row ignored) */
G3Xcoord g3x_Mat_x_Coord3d(G3Xhmat A, double x, double y, double z, double delta);
/* the same (the name 6d's header gives it) */
G3Xcoord g3x_Mat_x_Coord2d(G3Xhmat A, double x, double y, double z, double delta);
/* the product A B (apply B first, then A) */
G3Xhmat g3x_Mat_x_Mat(G3Xhmat A, G3Xhmat B);
/* 6e: writes M^-1 to *Mi (Mi may be NULL) and returns true; false, *Mi untouched, if singular */
bool g3x_Mat_Invert(G3Xhmat M, G3Xhmat* Mi);
/* prints A to stdout as 4 rows "|a_i0\ta_i1\ta_i2\ta_i3|" (%f), row 0 first */
void g3x_Mat_print(G3Xhmat A);
/* the transpose of src (libg3x's conversion between row- and column-major storage) */
G3Xhmat g3x_FormatGLmat(G3Xhmat src);

#ifdef __cplusplus
}
#endif

#endif /* ILLUM_G3X_TRANSFO_H */
