/* libg3x compatibility layer (illum): points, vectors and their operations (g3x_geom.h, 6d/6e).
 * C99 header, usable from C and C++. All functions are pure except g3x_Normalize (in place),
 * g3x_RandomVector (uses rand()) and the two OpenGL wrappers (need a current GL context). */
#ifndef ILLUM_G3X_GEOM_H
#define ILLUM_G3X_GEOM_H

#include <math.h> /* the macro forms below use sqrt */

#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* a point or vector of R^3; G3Xpoint and G3Xvector are the same type */
typedef struct {
  double x, y, z;
} G3Xcoord;
typedef G3Xcoord G3Xpoint, G3Xvector;

/* --- construction ------------------------------------------------------------------------ */
/* the point (x, y, z) */
G3Xpoint g3x_Point(double x, double y, double z);
/* the vector (x, y, z) */
G3Xvector g3x_Vector3d(double x, double y, double z);
/* the vector AB = B - A */
G3Xvector g3x_Vector(G3Xpoint A, G3Xpoint B);
/* the vector AB = B - A (6e name of g3x_Vector) */
G3Xvector g3x_Vector2p(G3Xpoint A, G3Xpoint B);
/* a random vector, each component uniform in [-maxsize, maxsize] (libg3x: three calls of
   g3x_Rand_MinMax, x first), drawn with rand() */
G3Xvector g3x_RandomVector(double maxsize);

/* --- arithmetic -------------------------------------------------------------------------- */
/* U + V */
G3Xvector g3x_AddVect(G3Xvector U, G3Xvector V);
/* U - V */
G3Xvector g3x_SubVect(G3Xvector U, G3Xvector V);
/* the midpoint of A and B */
G3Xpoint g3x_Milieu(G3Xpoint A, G3Xpoint B);
/* the centroid (A + B + C) / 3 */
G3Xpoint g3x_Baryc3(G3Xpoint A, G3Xpoint B, G3Xpoint C);
/* V * k (each component scaled by k) */
G3Xvector g3x_mapscal3(G3Xvector V, double k);
/* the component-wise product (U.x V.x, U.y V.y, U.z V.z) */
G3Xvector g3x_mapvect3(G3Xvector U, G3Xvector V);

/* --- products ---------------------------------------------------------------------------- */
/* the dot product U.V */
double g3x_ProdScal(G3Xvector U, G3Xvector V);
/* the dot product AB.AC */
double g3x_ProdScal3P(G3Xpoint A, G3Xpoint B, G3Xpoint C);
/* the cross product U x V */
G3Xvector g3x_ProdVect(G3Xvector U, G3Xvector V);
/* the dot product AB.U */
double g3x_ProdScal2P1V(G3Xpoint A, G3Xpoint B, G3Xvector U);
/* the cross product AB x AC */
G3Xvector g3x_ProdVect3P(G3Xpoint A, G3Xpoint B, G3Xpoint C);
/* the cross product AB x U */
G3Xvector g3x_ProdVect2P1V(G3Xpoint A, G3Xpoint B, G3Xvector U);
/* the cross product U x AB */
G3Xvector g3x_ProdVect1V2P(G3Xvector U, G3Xpoint A, G3Xpoint B);
/* U / |U| (U itself when it is zero) */
G3Xvector g3x_NormalVector(G3Xvector U);
/* AB / |AB| (zero when A = B) */
G3Xvector g3x_NormalVector2P(G3Xpoint A, G3Xpoint B);

/* --- norms and distances ----------------------------------------------------------------- */
/* normalises *V in place and returns its former norm; a zero vector is left unchanged (0) */
double g3x_Normalize(G3Xvector* V);
/* |V|^2 */
double g3x_SqrNorm(G3Xvector V);
/* |V| (Euclidean norm) */
double g3x_Norm(G3Xvector V);
/* |AB|^2 */
double g3x_SqrDist(G3Xpoint A, G3Xpoint B);
/* |AB| */
double g3x_Dist(G3Xpoint A, G3Xpoint B);
/* max(|x|, |y|, |z|): the max norm, despite libg3x's name */
double g3x_NormL2(G3Xvector V);
/* cos(U, V) = U.V / (|U| |V|), clamped to [-1, 1]; 0 when U or V is zero */
double g3x_CosVect(G3Xvector U, G3Xvector V);
/* sin(U, V) = |U x V| / (|U| |V|), clamped to [0, 1]; 0 when U or V is zero */
double g3x_SinVect(G3Xvector U, G3Xvector V);

/* --- libg3x's trigonometric tables: 720 entries, one per half degree ------------------------
 * Idx: entry idx % 720 (idx >= 0); Rad / Deg: the entry of |angle| truncated to the half
 * degree below, sin with the sign of the angle. Less precise than cos/sin (up to 0.5 degree),
 * and the same quantisation as libg3x. */
bool g3x_InitTrigonometric(void); /* nothing to do: the tables are built on first use */
double g3x_Idxcos(int idx);
double g3x_Idxsin(int idx);
double g3x_Radcos(double rad);
double g3x_Radsin(double rad);
double g3x_Degcos(double deg);
double g3x_Degsin(double deg);

/* --- OpenGL 1.x wrappers (need a current compatibility-profile context) ------------------- */
/* glVertex3d(P.x, P.y, P.z) */
void g3x_Vertex3dv(G3Xpoint P);
/* glNormal3d(N.x, N.y, N.z) */
void g3x_Normal3dv(G3Xvector N);

#ifdef __cplusplus
}
#endif

/* libg3x's old macro forms, "kept for compatibility with older versions". */
/* clang-format off */
#ifdef __cplusplus
#define G3X_COORD_(x, y, z) G3Xcoord{(x), (y), (z)}
#else
#define G3X_COORD_(x, y, z) (G3Xcoord){(x), (y), (z)}
#endif
#define G3Xmilieu(A,B)          G3X_COORD_(0.5*((A).x+(B).x), 0.5*((A).y+(B).y), 0.5*((A).z+(B).z))
#define G3Xdefvector(A,B)       G3X_COORD_((B).x-(A).x, (B).y-(A).y, (B).z-(A).z)
#define G3Xaddvector(U,V)       G3X_COORD_((U).x+(V).x, (U).y+(V).y, (U).z+(V).z)
#define G3Xdifvector(U,V)       G3X_COORD_((U).x-(V).x, (U).y-(V).y, (U).z-(V).z)
#define G3Xmulvector(U,a)       G3X_COORD_(((double)(a))*(U).x, ((double)(a))*(U).y, ((double)(a))*(U).z)
#define G3Xpointplusvector(A,V) G3X_COORD_((A).x+(V).x, (A).y+(V).y, (A).z+(V).z)
#define G3Xsqrdist(A,B)         (SQR((B).x-(A).x)+SQR((B).y-(A).y)+SQR((B).z-(A).z))
#define G3Xdist(A,B)            (sqrt(G3Xsqrdist((A),(B))))
#define G3Xsqrnorm(U)           (SQR((U).x)+SQR((U).y)+SQR((U).z))
#define G3Xnorm(U)              (sqrt(G3Xsqrnorm(U)))
#define G3Xprodscal(U,V)        (((U).x*(V).x)+((U).y*(V).y)+((U).z*(V).z))
/* clang-format on */

#endif /* ILLUM_G3X_GEOM_H */
