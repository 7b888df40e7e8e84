// libg3x compatibility layer: points, vectors and their operations (see include/g3x/g3x_geom.h).
#include <epoxy/gl.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "g3x/g3x_geom.h"
#include "g3x/g3x_tools.h"

namespace {

G3Xcoord make(double x, double y, double z) {
  G3Xcoord c;
  c.x = x;
  c.y = y;
  c.z = z;
  return c;
}

// The half-degree tables (libg3x builds them in g3x_InitWindow; here on first use).
struct CosSin {
  double c, s;
};
const double kHalfDegreesPerRadian = 114.591559026;  // 360 / π, libg3x's constant

CosSin lut(long long idx) {
  static const std::vector<CosSin> table = [] {
    std::vector<CosSin> t(720);
    const double step = 3.14159265358979323846 / 360.0;
    for (int i = 0; i < 720; ++i) t[i] = {std::cos(i * step), std::sin(i * step)};
    return t;
  }();
  long long i = idx % 720;
  if (i < 0) i += 720;  // libg3x indexes with i % 720 and reads outside the table for i < 0
  return table[static_cast<std::size_t>(i)];
}

// The table index of |angle| in half degrees: the truncation, taken modulo 720 in double
// first (floor(x) mod 720 = floor(fmod(x, 720)) for x >= 0), so that a huge angle (1e19) is not
// converted to an integer out of range; NaN and infinities give index 0.
long long halfDegrees(double halfDegreesValue) {
  const double x = std::fmod(std::fabs(halfDegreesValue), 720.0);
  return std::isfinite(x) ? static_cast<long long>(x) : 0;
}

}  // namespace

extern "C" {

G3Xpoint g3x_Point(double x, double y, double z) { return make(x, y, z); }

G3Xvector g3x_Vector3d(double x, double y, double z) { return make(x, y, z); }

G3Xvector g3x_Vector(G3Xpoint A, G3Xpoint B) { return make(B.x - A.x, B.y - A.y, B.z - A.z); }

G3Xvector g3x_Vector2p(G3Xpoint A, G3Xpoint B) { return g3x_Vector(A, B); }

G3Xvector g3x_RandomVector(double maxsize) {
  // libg3x 6d: each component g3x_Rand_MinMax(-maxsize, +maxsize), drawn x, y, z in turn (a
  // cube, not a ball, despite the header's "norm < maxnorm").
  const double x = g3x_Rand_MinMax(-maxsize, maxsize);
  const double y = g3x_Rand_MinMax(-maxsize, maxsize);
  const double z = g3x_Rand_MinMax(-maxsize, maxsize);
  return make(x, y, z);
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

double g3x_ProdScal2P1V(G3Xpoint A, G3Xpoint B, G3Xvector U) {
  return g3x_ProdScal(g3x_Vector(A, B), U);
}

G3Xvector g3x_ProdVect2P1V(G3Xpoint A, G3Xpoint B, G3Xvector U) {
  return g3x_ProdVect(g3x_Vector(A, B), U);
}

G3Xvector g3x_ProdVect1V2P(G3Xvector U, G3Xpoint A, G3Xpoint B) {
  return g3x_ProdVect(U, g3x_Vector(A, B));
}

G3Xvector g3x_NormalVector(G3Xvector U) {
  g3x_Normalize(&U);
  return U;
}

G3Xvector g3x_NormalVector2P(G3Xpoint A, G3Xpoint B) { return g3x_NormalVector(g3x_Vector(A, B)); }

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

// libg3x's trigonometric look-up tables: 720 values, one per half degree of [0, 2π).
// Angles are truncated (not rounded) to the half degree below |angle|; sin takes the sign
// of the angle back, cos is even. Same quantisation as libg3x, so shapes built with these
// functions have the same vertices.
bool g3x_InitTrigonometric(void) { return true; }

double g3x_Idxcos(int idx) { return lut(idx).c; }
double g3x_Idxsin(int idx) { return lut(idx).s; }

double g3x_Radcos(double rad) { return lut(halfDegrees(rad * kHalfDegreesPerRadian)).c; }
double g3x_Radsin(double rad) {
  return (rad < 0.0 ? -1.0 : 1.0) * lut(halfDegrees(rad * kHalfDegreesPerRadian)).s;
}

double g3x_Degcos(double deg) { return lut(halfDegrees(deg * 2.0)).c; }
double g3x_Degsin(double deg) { return (deg < 0.0 ? -1.0 : 1.0) * lut(halfDegrees(deg * 2.0)).s; }

void g3x_Vertex3dv(G3Xpoint P) { glVertex3d(P.x, P.y, P.z); }

void g3x_Normal3dv(G3Xvector N) { glNormal3d(N.x, N.y, N.z); }

}  // extern "C"
