// libg3x's quaternions (include/g3x/g3x_quaternions.h): q = (r, v), Hamilton's product; a unit
// quaternion (cos a/2, sin a/2 u) is the rotation of angle a about the unit axis u, p -> q p q^-1.
#include <cmath>
#include <cstdio>

#include "g3x/g3x_quaternions.h"

namespace {

G3Xquat make(double r, double x, double y, double z) {
  G3Xquat q;
  q.r = r;
  q.v.x = x;
  q.v.y = y;
  q.v.z = z;
  return q;
}

}  // namespace

extern "C" {

void g3x_QuatIdentity(G3Xquat A) { (void)A; }

G3Xquat g3x_QuatSet(double r, G3Xvector v) { return make(r, v.x, v.y, v.z); }
G3Xquat g3x_QuatSet4(double r, double x, double y, double z) { return make(r, x, y, z); }

G3Xquat g3x_QuatAdd(G3Xquat A, G3Xquat B) {
  return make(A.r + B.r, A.v.x + B.v.x, A.v.y + B.v.y, A.v.z + B.v.z);
}

G3Xquat g3x_QuatProd(G3Xquat A, G3Xquat B) {
  const G3Xvector w = g3x_ProdVect(A.v, B.v);
  return make(A.r * B.r - g3x_ProdScal(A.v, B.v), A.r * B.v.x + B.r * A.v.x + w.x,
              A.r * B.v.y + B.r * A.v.y + w.y, A.r * B.v.z + B.r * A.v.z + w.z);
}

G3Xquat g3x_QuatConj(G3Xquat A) { return make(A.r, -A.v.x, -A.v.y, -A.v.z); }

double g3x_QuatSqrNorm(G3Xquat A) { return A.r * A.r + g3x_SqrNorm(A.v); }
double g3x_QuatNorm(G3Xquat A) { return std::sqrt(g3x_QuatSqrNorm(A)); }

G3Xquat g3x_QuatScalMap(G3Xquat A, double a) {
  return make(a * A.r, a * A.v.x, a * A.v.y, a * A.v.z);
}

G3Xquat g3x_QuatNormalize(G3Xquat A) {
  const double n = g3x_QuatNorm(A);
  return n > 0 ? g3x_QuatScalMap(A, 1.0 / n) : make(0, 0, 0, 0);
}

G3Xquat g3x_QuatInv(G3Xquat A) {
  const double n2 = g3x_QuatSqrNorm(A);
  return n2 > 0 ? g3x_QuatScalMap(g3x_QuatConj(A), 1.0 / n2) : make(0, 0, 0, 0);
}

G3Xhmat g3x_QuatToHmat2(G3Xquat A) {
  // The rotation matrix of the unit quaternion (w, x, y, z), column-major as G3Xhmat.
  const double w = A.r, x = A.v.x, y = A.v.y, z = A.v.z;
  G3Xhmat M = g3x_Identity();
  M.m[a00] = 1 - 2 * (y * y + z * z);
  M.m[a01] = 2 * (x * y - w * z);
  M.m[a02] = 2 * (x * z + w * y);
  M.m[a10] = 2 * (x * y + w * z);
  M.m[a11] = 1 - 2 * (x * x + z * z);
  M.m[a12] = 2 * (y * z - w * x);
  M.m[a20] = 2 * (x * z - w * y);
  M.m[a21] = 2 * (y * z + w * x);
  M.m[a22] = 1 - 2 * (x * x + y * y);
  return M;
}

void g3x_QuatToHmat(G3Xquat A, G3Xhmat M) {
  M = g3x_QuatToHmat2(A);  // M is a copy (6d's signature): nothing reaches the caller
  (void)M;
}

void g3x_QuatPrint(G3Xquat A) {
  std::fprintf(stderr, "Quaternion : [%f|(%f,%f,%f)] ||Q||=%f\n", A.r, A.v.x, A.v.y, A.v.z,
               g3x_QuatNorm(A));
}

G3Xcoord g3x_QuatRot2(G3Xquat Qrot, G3Xcoord src) {
  const G3Xquat p =
      g3x_QuatProd(g3x_QuatProd(Qrot, make(0, src.x, src.y, src.z)), g3x_QuatInv(Qrot));
  return p.v;
}

G3Xcoord g3x_AxeRadRot2(G3Xvector v, double rad, G3Xcoord src) {
  const G3Xvector u = g3x_NormalVector(v);
  const double s = std::sin(0.5 * rad);
  return g3x_QuatRot2(make(std::cos(0.5 * rad), s * u.x, s * u.y, s * u.z), src);
}

void g3x_QuatRot(G3Xquat Qrot, G3Xcoord src, G3Xcoord dest) {
  dest = g3x_QuatRot2(Qrot, src);  // dest is a copy (6d's signature)
  (void)dest;
}

void g3x_AxeRadRot(G3Xvector v, double rad, G3Xcoord src, G3Xcoord dest) {
  dest = g3x_AxeRadRot2(v, rad, src);  // dest is a copy (6d's signature)
  (void)dest;
}

G3Xquat g3x_QuatAlign(G3Xvector v, G3Xvector const cible) {
  const G3Xvector a = g3x_NormalVector(v), b = g3x_NormalVector(cible);
  const double c = g3x_ProdScal(a, b);
  G3Xvector axis = g3x_ProdVect(a, b);
  if (g3x_Norm(axis) < 1e-12) {
    if (c > 0) return make(1, 0, 0, 0);  // already aligned
    // Opposite: half a turn about any axis orthogonal to a.
    axis = g3x_ProdVect(a, std::fabs(a.x) < 0.9 ? g3x_Vector3d(1, 0, 0) : g3x_Vector3d(0, 1, 0));
  }
  axis = g3x_NormalVector(axis);
  const double angle = std::acos(c < -1 ? -1 : c > 1 ? 1 : c);
  const double s = std::sin(0.5 * angle);
  return make(std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z);
}

}  // extern "C"
