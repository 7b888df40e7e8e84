// libg3x compatibility layer: points, vectors and their operations (see include/g3x/g3x_geom.h).
#include <epoxy/gl.h>

#include <cmath>
#include <cstdlib>

#include "g3x/g3x_geom.h"

namespace {

G3Xcoord make(double x, double y, double z) {
  G3Xcoord c;
  c.x = x;
  c.y = y;
  c.z = z;
  return c;
}

// A uniform double in [-1, 1] from rand().
double randomSigned() { return 2.0 * (static_cast<double>(std::rand()) / RAND_MAX) - 1.0; }

}  // namespace

extern "C" {

G3Xpoint g3x_Point(double x, double y, double z) { return make(x, y, z); }

G3Xvector g3x_Vector3d(double x, double y, double z) { return make(x, y, z); }

G3Xvector g3x_Vector(G3Xpoint A, G3Xpoint B) { return make(B.x - A.x, B.y - A.y, B.z - A.z); }

G3Xvector g3x_Vector2p(G3Xpoint A, G3Xpoint B) { return g3x_Vector(A, B); }

G3Xvector g3x_RandomVector(double maxsize) {
  // Rejection sampling in the unit ball (acceptance pi/6 per try), then scaled.
  double x, y, z, r2;
  do {
    x = randomSigned();
    y = randomSigned();
    z = randomSigned();
    r2 = x * x + y * y + z * z;
  } while (r2 > 1.0);
  return make(maxsize * x, maxsize * y, maxsize * z);
}

G3Xvector g3x_AddVect(G3Xvector U, G3Xvector V) { return make(U.x + V.x, U.y + V.y, U.z + V.z); }

G3Xvector g3x_SubVect(G3Xvector U, G3Xvector V) { return make(U.x - V.x, U.y - V.y, U.z - V.z); }

G3Xpoint g3x_Milieu(G3Xpoint A, G3Xpoint B) {
  return make(0.5 * (A.x + B.x), 0.5 * (A.y + B.y), 0.5 * (A.z + B.z));
}

G3Xpoint g3x_Baryc3(G3Xpoint A, G3Xpoint B, G3Xpoint C) {
  return make((A.x + B.x + C.x) / 3.0, (A.y + B.y + C.y) / 3.0, (A.z + B.z + C.z) / 3.0);
}

G3Xvector g3x_mapscal3(G3Xvector V, double k) { return make(V.x * k, V.y * k, V.z * k); }

G3Xvector g3x_mapvect3(G3Xvector U, G3Xvector V) { return make(U.x * V.x, U.y * V.y, U.z * V.z); }

double g3x_ProdScal(G3Xvector U, G3Xvector V) { return U.x * V.x + U.y * V.y + U.z * V.z; }

double g3x_ProdScal3P(G3Xpoint A, G3Xpoint B, G3Xpoint C) {
  return g3x_ProdScal(g3x_Vector(A, B), g3x_Vector(A, C));
}

G3Xvector g3x_ProdVect(G3Xvector U, G3Xvector V) {
  return make(U.y * V.z - U.z * V.y, U.z * V.x - U.x * V.z, U.x * V.y - U.y * V.x);
}

G3Xvector g3x_ProdVect3P(G3Xpoint A, G3Xpoint B, G3Xpoint C) {
  return g3x_ProdVect(g3x_Vector(A, B), g3x_Vector(A, C));
}

G3Xvector g3x_NormalVector(G3Xpoint A, G3Xpoint B, G3Xpoint C) {
  G3Xvector N = g3x_ProdVect3P(A, B, C);
  g3x_Normalize(&N);
  return N;
}

double g3x_Normalize(G3Xvector* V) {
  const double norm = g3x_Norm(*V);
  if (norm > 0.0) {
    V->x /= norm;
    V->y /= norm;
    V->z /= norm;
  }
  return norm;
}

double g3x_SqrNorm(G3Xvector V) { return g3x_ProdScal(V, V); }

double g3x_Norm(G3Xvector V) { return std::sqrt(g3x_SqrNorm(V)); }

double g3x_SqrDist(G3Xpoint A, G3Xpoint B) { return g3x_SqrNorm(g3x_Vector(A, B)); }

double g3x_Dist(G3Xpoint A, G3Xpoint B) { return std::sqrt(g3x_SqrDist(A, B)); }

double g3x_NormL2(G3Xvector V) {
  const double x = std::fabs(V.x), y = std::fabs(V.y), z = std::fabs(V.z);
  return MAX3(x, y, z);
}

double g3x_CosVect(G3Xvector U, G3Xvector V) {
  const double nn = g3x_Norm(U) * g3x_Norm(V);
  if (!(nn > 0.0)) return 0.0;
  const double c = g3x_ProdScal(U, V) / nn;
  return CLIP(-1.0, c, 1.0);  // rounding may step just outside [-1, 1]; acos() must not see it
}

double g3x_SinVect(G3Xvector U, G3Xvector V) {
  const double nn = g3x_Norm(U) * g3x_Norm(V);
  if (!(nn > 0.0)) return 0.0;
  const double s = g3x_Norm(g3x_ProdVect(U, V)) / nn;
  return MIN(s, 1.0);
}

void g3x_Vertex3dv(G3Xpoint P) { glVertex3d(P.x, P.y, P.z); }

void g3x_Normal3dv(G3Xvector N) { glNormal3d(N.x, N.y, N.z); }

}  // extern "C"
