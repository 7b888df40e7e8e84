/* g3x_quaternions.h -- libg3x 6d's quaternions (real part r, vector part v), on illum.
   The signatures are 6d's. Three of them pass their result by value (g3x_QuatIdentity's A,
   g3x_QuatToHmat's M, g3x_QuatRot's and g3x_AxeRadRot's dest), so, as in libg3x, they cannot
   hand anything back to the caller; the g3x_Quat*2 forms below return what they compute. */
#ifndef G3X_QUATERNIONS_H
#define G3X_QUATERNIONS_H

#include "g3x_geom.h"
#include "g3x_transfo.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  double r;
  G3Xvector v;
} G3Xquat;

/* 6d: sets a copy of A to (1, 0): no effect for the caller (kept for programs that call it). */
void g3x_QuatIdentity(G3Xquat A);
/* (r, v) and (r, (x, y, z)) */
G3Xquat g3x_QuatSet(double r, G3Xvector v);
G3Xquat g3x_QuatSet4(double r, double x, double y, double z);
/* A + B, and the Hamilton product A B = (ar br - av.bv, ar bv + br av + av x bv) */
G3Xquat g3x_QuatAdd(G3Xquat A, G3Xquat B);
G3Xquat g3x_QuatProd(G3Xquat A, G3Xquat B);
/* the conjugate (r, -v) */
G3Xquat g3x_QuatConj(G3Xquat A);
/* |A|^2 = r^2 + |v|^2 and |A| */
double g3x_QuatSqrNorm(G3Xquat A);
double g3x_QuatNorm(G3Xquat A);
/* A / |A|, or (0, 0) when |A| is zero */
G3Xquat g3x_QuatNormalize(G3Xquat A);
/* a A */
G3Xquat g3x_QuatScalMap(G3Xquat A, double a);
/* the inverse conj(A) / |A|^2, or (0, 0) when |A| is zero */
G3Xquat g3x_QuatInv(G3Xquat A);
/* 6d's form (M by value: no effect for the caller), and the rotation matrix of unit A */
void g3x_QuatToHmat(G3Xquat A, G3Xhmat M);
G3Xhmat g3x_QuatToHmat2(G3Xquat A);
/* prints A on stderr */
void g3x_QuatPrint(G3Xquat A);
/* 6d's forms (dest by value: no effect for the caller), and the rotated point: Q src Q^-1 for
   unit Q; the rotation of angle rad about axis v */
void g3x_QuatRot(G3Xquat Qrot, G3Xcoord src, G3Xcoord dest);
void g3x_AxeRadRot(G3Xvector v, double rad, G3Xcoord src, G3Xcoord dest);
G3Xcoord g3x_QuatRot2(G3Xquat Qrot, G3Xcoord src);
G3Xcoord g3x_AxeRadRot2(G3Xvector v, double rad, G3Xcoord src);
/* the unit quaternion of the shortest rotation taking the direction of v onto that of cible */
G3Xquat g3x_QuatAlign(G3Xvector v, G3Xvector const cible);

#ifdef __cplusplus
}
#endif
#endif
