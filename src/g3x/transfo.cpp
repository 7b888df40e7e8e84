// libg3x compatibility layer: 4x4 homogeneous matrices (see include/g3x/g3x_transfo.h).
#include <cmath>
#include <cstdio>
#include <utility>

#include "g3x/g3x_transfo.h"

namespace {

// Element (row i, column j) of a column-major matrix (the functions take matrices by value).
inline double& at(G3Xhmat& M, int i, int j) { return M.m[4 * j + i]; }

G3Xhmat zero() {
  G3Xhmat M;
  for (double& v : M.m) v = 0.0;
  return M;
}

G3Xhmat diagonal(double d0, double d1, double d2) {
  G3Xhmat M = zero();
  at(M, 0, 0) = d0;
  at(M, 1, 1) = d1;
  at(M, 2, 2) = d2;
  at(M, 3, 3) = 1.0;
  return M;
}

// The rotation by angle a in the plane of axes (p, q), taking p towards q: with (p, q) =
// (y, z), (z, x), (x, y) it is the right-handed rotation about x, y, z respectively.
G3Xhmat planeRotation(int p, int q, double a) {
  G3Xhmat M = g3x_Identity();
  const double c = std::cos(a), s = std::sin(a);
  at(M, p, p) = c;
  at(M, p, q) = -s;
  at(M, q, p) = s;
  at(M, q, q) = c;
  return M;
}

}  // namespace

extern "C" {

G3Xhmat g3x_Identity(void) { return diagonal(1.0, 1.0, 1.0); }

G3Xhmat g3x_Translation1v(G3Xvector t) { return g3x_Translation3d(t.x, t.y, t.z); }

G3Xhmat g3x_Translation3d(double tx, double ty, double tz) {
  G3Xhmat M = g3x_Identity();
  at(M, 0, 3) = tx;
  at(M, 1, 3) = ty;
  at(M, 2, 3) = tz;
  return M;
}

G3Xhmat g3x_Homothetie1v(G3Xvector h) { return diagonal(h.x, h.y, h.z); }

G3Xhmat g3x_Homothetie3d(double hx, double hy, double hz) { return diagonal(hx, hy, hz); }

G3Xhmat g3x_RotationX(double a_radians) { return planeRotation(1, 2, a_radians); }

G3Xhmat g3x_RotationY(double a_radians) { return planeRotation(2, 0, a_radians); }

G3Xhmat g3x_RotationZ(double a_radians) { return planeRotation(0, 1, a_radians); }

G3Xcoord g3x_Mat_x_Coord3d(G3Xhmat A, double x, double y, double z, double delta) {
  G3Xcoord r;
  r.x = at(A, 0, 0) * x + at(A, 0, 1) * y + at(A, 0, 2) * z + at(A, 0, 3) * delta;
  r.y = at(A, 1, 0) * x + at(A, 1, 1) * y + at(A, 1, 2) * z + at(A, 1, 3) * delta;
  r.z = at(A, 2, 0) * x + at(A, 2, 1) * y + at(A, 2, 2) * z + at(A, 2, 3) * delta;
  return r;
}

G3Xvector g3x_Mat_x_Vector(G3Xhmat A, G3Xvector V) {
  return g3x_Mat_x_Coord3d(A, V.x, V.y, V.z, 0.0);
}

G3Xcoord g3x_Mat_x_Coord2d(G3Xhmat A, double x, double y, double z, double delta) {
  return g3x_Mat_x_Coord3d(A, x, y, z, delta);
}

G3Xpoint g3x_Mat_x_Point(G3Xhmat A, G3Xpoint P) { return g3x_Mat_x_Coord3d(A, P.x, P.y, P.z, 1.0); }

G3Xhmat g3x_Mat_x_Mat(G3Xhmat A, G3Xhmat B) {
  G3Xhmat C;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += at(A, i, k) * at(B, k, j);
      at(C, i, j) = sum;
    }
  }
  return C;
}

bool g3x_Mat_Invert(G3Xhmat M, G3Xhmat* Mi) {
  // Gauss-Jordan elimination with partial pivoting on [M | I]. M is singular when the best
  // pivot of a column is 0 or negligible against the largest element of M (relative 1e-14).
  double scale = 0.0;
  for (double v : M.m) scale = std::fmax(scale, std::fabs(v));
  const double tiny = 1e-14 * scale;
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;

  G3Xhmat A = M, R = g3x_Identity();
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 4; ++row) {
      if (std::fabs(at(A, row, col)) > std::fabs(at(A, pivot, col))) pivot = row;
    }
    if (!(std::fabs(at(A, pivot, col)) > tiny)) return false;
    if (pivot != col) {
      for (int j = 0; j < 4; ++j) {
        std::swap(at(A, pivot, j), at(A, col, j));
        std::swap(at(R, pivot, j), at(R, col, j));
      }
    }
    const double inv = 1.0 / at(A, col, col);
    for (int j = 0; j < 4; ++j) {
      at(A, col, j) *= inv;
      at(R, col, j) *= inv;
    }
    for (int row = 0; row < 4; ++row) {
      if (row == col) continue;
      const double f = at(A, row, col);
      if (f == 0.0) continue;
      for (int j = 0; j < 4; ++j) {
        at(A, row, j) -= f * at(A, col, j);
        at(R, row, j) -= f * at(R, col, j);
      }
    }
  }
  if (Mi != nullptr) *Mi = R;
  return true;
}

void g3x_Mat_print(G3Xhmat A) {
  for (int i = 0; i < 4; ++i) {
    std::printf("|%f\t%f\t%f\t%f|\n", at(A, i, 0), at(A, i, 1), at(A, i, 2), at(A, i, 3));
  }
}

G3Xhmat g3x_FormatGLmat(G3Xhmat src) {
  G3Xhmat T;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) at(T, i, j) = at(src, j, i);
  }
  return T;
}

}  // extern "C"
