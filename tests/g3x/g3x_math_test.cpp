// The libg3x compatibility layer's maths (libg3x.md §1.5, §1.6): g3x_types.h macros, points and
// vectors, homogeneous matrices (column-major, as OpenGL), colours, HSV and colour maps.
// Closed-form values; tolerances: 1e-12 for double maths, 1e-6 for float colours.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

// After the system headers: the g3x headers define short macros (PI, MIN, a00, c00, ...).
#include "g3x/g3x_colors.h"
#include "g3x/g3x_geom.h"
#include "g3x/g3x_quaternions.h"
#include "g3x/g3x_tools.h"
#include "g3x/g3x_transfo.h"

namespace {

constexpr double kEps = 1e-12;
constexpr float kEpsF = 1e-6f;

void expectCoord(G3Xcoord a, double x, double y, double z, double eps = kEps) {
  EXPECT_NEAR(a.x, x, eps);
  EXPECT_NEAR(a.y, y, eps);
  EXPECT_NEAR(a.z, z, eps);
}

void expectColor(G3Xcolor c, float r, float g, float b, float a, float eps = kEpsF) {
  EXPECT_NEAR(c.r, r, eps);
  EXPECT_NEAR(c.g, g, eps);
  EXPECT_NEAR(c.b, b, eps);
  EXPECT_NEAR(c.a, a, eps);
}

void expectMat(const G3Xhmat& A, const G3Xhmat& B, double eps = kEps) {
  for (int k = 0; k < 16; ++k) EXPECT_NEAR(A.m[k], B.m[k], eps) << "element " << k;
}

// A general invertible affine matrix, built with the course idiom M = T·Rz·Ry·Rx·S.
G3Xhmat courseMatrix() {
  G3Xhmat M = g3x_Homothetie3d(2.0, 0.5, 3.0);
  M = g3x_Mat_x_Mat(g3x_RotationX(0.3), M);
  M = g3x_Mat_x_Mat(g3x_RotationY(-1.1), M);
  M = g3x_Mat_x_Mat(g3x_RotationZ(2.0), M);
  M = g3x_Mat_x_Mat(g3x_Translation3d(1.0, -2.0, 0.5), M);
  return M;
}

// glRotate's matrix for angle a (radians) about the unit axis (x, y, z) (OpenGL 2.1 spec
// §2.11.2), column-major.
G3Xhmat glRotate(double a, double x, double y, double z) {
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  const double r[3][3] = {{x * x * t + c, x * y * t - z * s, x * z * t + y * s},
                          {y * x * t + z * s, y * y * t + c, y * z * t - x * s},
                          {x * z * t - y * s, y * z * t + x * s, z * z * t + c}};
  G3Xhmat M = g3x_Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M.m[4 * j + i] = r[i][j];
  return M;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// g3x_types.h
// ---------------------------------------------------------------------------------------------

TEST(G3xTypes, Macros) {
  EXPECT_DOUBLE_EQ(PI, std::acos(-1.0));
  // Constants to multiply by, as in libg3x (angle * DegToRad).
  EXPECT_NEAR(180.0 * DegToRad, PI, 1e-13);
  EXPECT_NEAR(90 * DegToRad, PI / 2, 1e-13);
  EXPECT_NEAR(PI / 4 * RadToDeg, 45.0, 1e-12);
  EXPECT_NEAR(PI_2, PI / 2, 1e-15);
  EXPECT_NEAR(PI_4, PI / 4, 1e-15);
  EXPECT_NEAR(Racin2, std::sqrt(2.0), 1e-14);
  static_assert(sizeof(uchar) == 1 && sizeof(ushort) == 2 && sizeof(uint) == 4, "libg3x's types");
  static_assert(sizeof(ulint) == sizeof(unsigned long), "ulint");
  EXPECT_EQ(SQR(3), 9);
  EXPECT_EQ(SQR(1 + 2), 9);  // the argument is parenthesised
  EXPECT_EQ(MIN(2, -3), -3);
  EXPECT_EQ(MAX(2, -3), 2);
  EXPECT_EQ(MIN3(4, 1, 7), 1);
  EXPECT_EQ(MIN3(4, 7, 1), 1);
  EXPECT_EQ(MAX3(4, 9, 7), 9);
  EXPECT_EQ(MAX3(9, 4, 7), 9);
  EXPECT_DOUBLE_EQ(CLIP(0.0, 1.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(CLIP(0.0, -0.5, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(CLIP(0.0, 0.25, 1.0), 0.25);
  EXPECT_TRUE(G3Xiszero(0.0));
  EXPECT_TRUE(G3Xiszero(1e-21));
  EXPECT_TRUE(G3Xiszero(-1e-21));
  EXPECT_FALSE(G3Xiszero(1e-19));
  EXPECT_FALSE(G3Xiszero(-1e-19));
  const bool b = true;  // C++'s own bool; C gets <stdbool.h>
  EXPECT_TRUE(b);
}

// ---------------------------------------------------------------------------------------------
// g3x_geom.h
// ---------------------------------------------------------------------------------------------

TEST(G3xGeom, ConstructionAndArithmetic) {
  const G3Xpoint A = g3x_Point(1, 2, 3), B = g3x_Point(4, -2, 5), C = g3x_Point(-2, 3, 1);
  expectCoord(A, 1, 2, 3);
  expectCoord(g3x_Vector3d(-1, 0.5, 7), -1, 0.5, 7);
  expectCoord(g3x_Vector(A, B), 3, -4, 2);
  expectCoord(g3x_Vector2p(A, B), 3, -4, 2);
  expectCoord(g3x_AddVect(A, B), 5, 0, 8);
  expectCoord(g3x_SubVect(A, B), -3, 4, -2);
  expectCoord(g3x_Milieu(A, B), 2.5, 0, 4);
  expectCoord(g3x_Baryc3(A, B, C), 1, 1, 3);
  expectCoord(g3x_mapscal3(A, -2), -2, -4, -6);
  expectCoord(g3x_mapvect3(A, B), 4, -4, 15);
}

TEST(G3xGeom, Products) {
  const G3Xvector X = g3x_Vector3d(1, 0, 0), Y = g3x_Vector3d(0, 1, 0), Z = g3x_Vector3d(0, 0, 1);
  expectCoord(g3x_ProdVect(X, Y), 0, 0, 1);  // right-handed
  expectCoord(g3x_ProdVect(Y, Z), 1, 0, 0);
  expectCoord(g3x_ProdVect(Z, X), 0, 1, 0);
  expectCoord(g3x_ProdVect(Y, X), 0, 0, -1);
  const G3Xvector U = g3x_Vector3d(1, 2, 3), V = g3x_Vector3d(4, 5, 6);
  EXPECT_DOUBLE_EQ(g3x_ProdScal(U, V), 32);
  expectCoord(g3x_ProdVect(U, V), -3, 6, -3);

  const G3Xpoint A = g3x_Point(1, 1, 1), B = g3x_Point(2, 3, 4), C = g3x_Point(5, 6, 7);
  // AB = (1,2,3) = U, AC = (4,5,6) = V.
  EXPECT_DOUBLE_EQ(g3x_ProdScal3P(A, B, C), 32);
  expectCoord(g3x_ProdVect3P(A, B, C), -3, 6, -3);
  // AB.U, AB x U, U x AB with AB = (1,2,3), U = (0,0,1).
  EXPECT_DOUBLE_EQ(g3x_ProdScal2P1V(A, B, Z), 3);
  expectCoord(g3x_ProdVect2P1V(A, B, Z), 2, -1, 0);
  expectCoord(g3x_ProdVect1V2P(Z, A, B), -2, 1, 0);
  // 6d's g3x_NormalVector(U) = U/|U| and g3x_NormalVector2P(A, B) = AB/|AB|.
  expectCoord(g3x_NormalVector(g3x_Vector3d(0, 3, -4)), 0, 0.6, -0.8);
  const double s = 1 / std::sqrt(14.0);
  expectCoord(g3x_NormalVector2P(A, B), s, 2 * s, 3 * s);
  // A zero vector stays zero, no NaN.
  expectCoord(g3x_NormalVector(g3x_Vector3d(0, 0, 0)), 0, 0, 0);
  expectCoord(g3x_NormalVector2P(A, A), 0, 0, 0);
  // The old macro forms.
  expectCoord(G3Xmilieu(A, B), 1.5, 2, 2.5);
  expectCoord(G3Xdefvector(A, B), 1, 2, 3);
  expectCoord(G3Xaddvector(U, V), 5, 7, 9);
  expectCoord(G3Xdifvector(U, V), -3, -3, -3);
  expectCoord(G3Xmulvector(U, 2), 2, 4, 6);
  expectCoord(G3Xpointplusvector(A, U), 2, 3, 4);
  EXPECT_DOUBLE_EQ(G3Xsqrdist(A, B), 14);
  EXPECT_DOUBLE_EQ(G3Xdist(A, B), std::sqrt(14.0));
  EXPECT_DOUBLE_EQ(G3Xsqrnorm(U), 14);
  EXPECT_DOUBLE_EQ(G3Xnorm(V), std::sqrt(77.0));
  EXPECT_DOUBLE_EQ(G3Xprodscal(U, V), 32);
}

TEST(G3xGeom, NormsAndDistances) {
  G3Xvector V = g3x_Vector3d(3, 0, -4);
  EXPECT_DOUBLE_EQ(g3x_SqrNorm(V), 25);
  EXPECT_DOUBLE_EQ(g3x_Norm(V), 5);
  EXPECT_DOUBLE_EQ(g3x_Normalize(&V), 5);  // the former norm
  expectCoord(V, 0.6, 0, -0.8);
  EXPECT_NEAR(g3x_Norm(V), 1, kEps);
  G3Xvector zero = g3x_Vector3d(0, 0, 0);
  EXPECT_EQ(g3x_Normalize(&zero), 0);
  expectCoord(zero, 0, 0, 0);  // unchanged, no NaN

  const G3Xpoint A = g3x_Point(1, 2, 3), B = g3x_Point(3, 5, 9);  // AB = (2, 3, 6), |AB| = 7
  EXPECT_DOUBLE_EQ(g3x_SqrDist(A, B), 49);
  EXPECT_DOUBLE_EQ(g3x_Dist(A, B), 7);
  EXPECT_DOUBLE_EQ(g3x_NormL2(g3x_Vector3d(1, -7, 3)), 7);  // the max norm
  EXPECT_DOUBLE_EQ(g3x_NormL2(g3x_Vector3d(-2, 1, 1.5)), 2);
  EXPECT_DOUBLE_EQ(g3x_NormL2(g3x_Vector3d(0, 0, -0.5)), 0.5);
}

TEST(G3xGeom, CosAndSinOfTwoVectors) {
  const G3Xvector X = g3x_Vector3d(2, 0, 0), XY = g3x_Vector3d(3, 3, 0);
  EXPECT_NEAR(g3x_CosVect(X, XY), std::sqrt(0.5), kEps);
  EXPECT_NEAR(g3x_SinVect(X, XY), std::sqrt(0.5), kEps);
  EXPECT_NEAR(g3x_CosVect(X, g3x_Vector3d(-5, 0, 0)), -1, kEps);
  EXPECT_NEAR(g3x_SinVect(X, g3x_Vector3d(-5, 0, 0)), 0, kEps);
  EXPECT_NEAR(g3x_CosVect(X, g3x_Vector3d(0, 0, 7)), 0, kEps);
  EXPECT_NEAR(g3x_SinVect(X, g3x_Vector3d(0, 0, 7)), 1, kEps);
  // 60 degrees: cos 1/2, sin sqrt(3)/2.
  const G3Xvector W = g3x_Vector3d(1, std::sqrt(3.0), 0);
  EXPECT_NEAR(g3x_CosVect(X, W), 0.5, kEps);
  EXPECT_NEAR(g3x_SinVect(X, W), std::sqrt(3.0) / 2, kEps);
  // A zero vector gives 0, not NaN; parallel vectors stay within [-1, 1].
  EXPECT_EQ(g3x_CosVect(X, g3x_Vector3d(0, 0, 0)), 0);
  EXPECT_EQ(g3x_SinVect(g3x_Vector3d(0, 0, 0), X), 0);
  const G3Xvector P = g3x_Vector3d(0.1, 0.7, 0.3);
  EXPECT_LE(g3x_CosVect(P, g3x_mapscal3(P, 3)), 1.0);
  EXPECT_NEAR(g3x_CosVect(P, g3x_mapscal3(P, 3)), 1.0, kEps);
}

TEST(G3xGeom, RandomVectorIsLibg3xsCubeOfRandCalls) {
  // libg3x 6d: each component is g3x_Rand_MinMax(-m, m) = m (1 - 2 rand() / (RAND_MAX + 1)),
  // x, y, z in turn; the same rand() sequence gives the same vector.
  std::srand(42);
  const double r1 = std::rand(), r2 = std::rand(), r3 = std::rand();
  std::srand(42);
  const G3Xvector a = g3x_RandomVector(2.0);
  const double k = 1.0 / (1.0 + RAND_MAX);
  expectCoord(a, 2.0 * (1 - 2 * r1 * k), 2.0 * (1 - 2 * r2 * k), 2.0 * (1 - 2 * r3 * k), 1e-15);
  // Uniform in the cube [-m, m]^3: π/6 of the draws fall in the inscribed ball; mean 0 (std of
  // the mean of one component ~ m / sqrt(3 n) = 0.023).
  std::srand(1234);
  int inBall = 0;
  double sum[3] = {0, 0, 0};
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const G3Xvector V = g3x_RandomVector(2.5);
    ASSERT_LE(g3x_NormL2(V), 2.5);
    if (g3x_Norm(V) <= 2.5) ++inBall;
    sum[0] += V.x, sum[1] += V.y, sum[2] += V.z;
  }
  EXPECT_NEAR(static_cast<double>(inBall) / n, PI / 6, 0.03);
  for (double m : sum) EXPECT_NEAR(m / n, 0.0, 0.1);
}

TEST(G3xTools, RandomValuesFollowLibg3xsFormula) {
  const double k = 1.0 / (1.0 + RAND_MAX);
  std::srand(7);
  const double r1 = std::rand(), r2 = std::rand(), r3 = std::rand();
  std::srand(7);
  EXPECT_DOUBLE_EQ(g3x_Rand_Delta(2.0, 10.0), 2.0 + 10.0 * (1 - 2 * r1 * k));
  EXPECT_DOUBLE_EQ(g3x_Rand_Percent(2.0, 0.1), 2.0 * (1 + 0.1 * (1 - 2 * r2 * k)));
  EXPECT_DOUBLE_EQ(g3x_Rand_MinMax(2.0, 10.0), 6.0 + 4.0 * (1 - 2 * r3 * k));
  for (int i = 0; i < 1000; ++i) {
    const double v = g3x_Rand_MinMax(-1.0, 3.0);
    ASSERT_GT(v, -1.0);
    ASSERT_LE(v, 3.0);
  }
}

TEST(G3xTools, TimersAndClock) {
  EXPECT_STREQ(g3x_Chrono(true), "real. : 00:00:00");  // the first call starts the count
  EXPECT_EQ(std::string(g3x_ProcTimer(false)).rfind("proc. : 00:00:", 0), 0u);
  G3Xclock c;
  g3x_GetTime(&c);
  EXPECT_LT(c.hh, 24u);
  EXPECT_LT(c.mm, 60u);
  EXPECT_LT(c.ss, 61u);
  EXPECT_LT(c.ms, 1000u);
  EXPECT_EQ(c.cs, c.ms / 10);
  EXPECT_EQ(c.ds, c.cs / 10);
  EXPECT_EQ(g3x_tempo(0.001), 0);
}

TEST(G3xGeom, TrigonometricTablesAsLibg3x) {
  // 720 entries, one per half degree; Idx wraps modulo 720.
  EXPECT_DOUBLE_EQ(g3x_Idxcos(0), 1.0);
  EXPECT_DOUBLE_EQ(g3x_Idxsin(180), std::sin(PI / 2));
  EXPECT_DOUBLE_EQ(g3x_Idxcos(120), std::cos(PI / 3));
  EXPECT_DOUBLE_EQ(g3x_Idxcos(720 + 120), std::cos(PI / 3));
  // Degrees: the half degree below |deg|; sin takes the sign back.
  EXPECT_DOUBLE_EQ(g3x_Degcos(60.0), std::cos(120 * PI / 360));
  EXPECT_DOUBLE_EQ(g3x_Degcos(60.4), std::cos(120 * PI / 360));  // truncated, not rounded
  EXPECT_DOUBLE_EQ(g3x_Degcos(-60.0), std::cos(120 * PI / 360));
  EXPECT_DOUBLE_EQ(g3x_Degsin(-30.0), -std::sin(60 * PI / 360));
  // Radians: index (int)(|rad| 114.591559026), libg3x's constant just under 360/π, so
  // exactly 1° lands on the entry of 0.5°.
  EXPECT_DOUBLE_EQ(g3x_Radcos(PI / 180), std::cos(PI / 360));
  EXPECT_DOUBLE_EQ(g3x_Radsin(-PI / 2), -std::sin(179 * PI / 360));
  EXPECT_DOUBLE_EQ(g3x_Radcos(0.3), std::cos(34 * PI / 360));  // 0.3 rad = 34.377 half degrees
  EXPECT_TRUE(g3x_InitTrigonometric());
}

TEST(G3xGeom, OpenGLWrappersExist) {
  // They need a GL context (exercised by the lead's window tests); here, that they link.
  void (*vertex)(G3Xpoint) = &g3x_Vertex3dv;
  void (*normal)(G3Xvector) = &g3x_Normal3dv;
  EXPECT_NE(vertex, nullptr);
  EXPECT_NE(normal, nullptr);
}

// ---------------------------------------------------------------------------------------------
// g3x_transfo.h
// ---------------------------------------------------------------------------------------------

TEST(G3xTransfo, IndexMacrosAreColumnMajor) {
  EXPECT_EQ(a00, 0);
  EXPECT_EQ(a10, 1);
  EXPECT_EQ(a20, 2);
  EXPECT_EQ(a30, 3);
  EXPECT_EQ(a01, 4);
  EXPECT_EQ(a21, 6);
  EXPECT_EQ(a12, 9);
  EXPECT_EQ(a03, 12);
  EXPECT_EQ(a13, 13);
  EXPECT_EQ(a23, 14);
  EXPECT_EQ(a33, 15);
  EXPECT_EQ(c00, 0);
  EXPECT_EQ(c10, 1);
  EXPECT_EQ(c31, 7);
  EXPECT_EQ(c02, 8);
  EXPECT_EQ(c03, 12);
  EXPECT_EQ(c23, 14);
  EXPECT_EQ(c33, 15);
}

TEST(G3xTransfo, IdentityTranslationScaling) {
  const G3Xhmat I = g3x_Identity();
  for (int k = 0; k < 16; ++k) EXPECT_EQ(I.m[k], (k % 5 == 0) ? 1.0 : 0.0) << k;

  const G3Xhmat T = g3x_Translation3d(1, 2, 3);
  EXPECT_EQ(T.m[12], 1);  // the translation is the 4th column: m[12..14], as glTranslate
  EXPECT_EQ(T.m[13], 2);
  EXPECT_EQ(T.m[14], 3);
  EXPECT_EQ(T.m[a03], 1);
  EXPECT_EQ(T.m[c23], 3);
  EXPECT_EQ(T.m[15], 1);
  EXPECT_EQ(T.m[3], 0);  // the last row is (0 0 0 1)
  EXPECT_EQ(T.m[7], 0);
  EXPECT_EQ(T.m[11], 0);
  for (int k : {0, 5, 10}) EXPECT_EQ(T.m[k], 1);
  expectMat(g3x_Translation1v(g3x_Vector3d(1, 2, 3)), T, 0.0);

  const G3Xhmat S = g3x_Homothetie3d(2, -3, 0.5);
  EXPECT_EQ(S.m[a00], 2);
  EXPECT_EQ(S.m[a11], -3);
  EXPECT_EQ(S.m[a22], 0.5);
  EXPECT_EQ(S.m[a33], 1);
  for (int k : {1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14}) EXPECT_EQ(S.m[k], 0) << k;
  expectMat(g3x_Homothetie1v(g3x_Vector3d(2, -3, 0.5)), S, 0.0);
}

TEST(G3xTransfo, RotationsOfTheBasisVectors) {
  const double q = PI / 2;
  const G3Xvector X = g3x_Vector3d(1, 0, 0), Y = g3x_Vector3d(0, 1, 0), Z = g3x_Vector3d(0, 0, 1);
  // Counter-clockwise looking down each axis (from its positive end towards the origin).
  expectCoord(g3x_Mat_x_Vector(g3x_RotationZ(q), X), 0, 1, 0);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationZ(q), Y), -1, 0, 0);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationZ(q), Z), 0, 0, 1);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationX(q), Y), 0, 0, 1);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationX(q), Z), 0, -1, 0);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationX(q), X), 1, 0, 0);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationY(q), Z), 1, 0, 0);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationY(q), X), 0, 0, -1);
  expectCoord(g3x_Mat_x_Vector(g3x_RotationY(q), Y), 0, 1, 0);
  // Column-major: element (row 1, column 0) of Rz(a) is sin a, stored at m[1].
  EXPECT_NEAR(g3x_RotationZ(0.4).m[1], std::sin(0.4), kEps);
  EXPECT_NEAR(g3x_RotationZ(0.4).m[4], -std::sin(0.4), kEps);
  // The same matrices as glRotate (in radians here) for any angle.
  for (double a : {0.7, -2.3, 3.0}) {
    expectMat(g3x_RotationX(a), glRotate(a, 1, 0, 0));
    expectMat(g3x_RotationY(a), glRotate(a, 0, 1, 0));
    expectMat(g3x_RotationZ(a), glRotate(a, 0, 0, 1));
  }
  // Two quarter turns make a half turn.
  expectMat(g3x_Mat_x_Mat(g3x_RotationX(q), g3x_RotationX(q)), g3x_RotationX(PI));
}

TEST(G3xTransfo, ProductsOfMatrices) {
  const G3Xhmat T = g3x_Translation3d(1, 2, 3), S = g3x_Homothetie3d(2, 2, 2);
  const G3Xhmat R = g3x_RotationZ(PI / 2);
  // A·B applies B first: (T·S)(p) = T(S(p)), (S·T)(p) = S(T(p)).
  const G3Xpoint P = g3x_Point(1, 1, 1);
  expectCoord(g3x_Mat_x_Point(g3x_Mat_x_Mat(T, S), P), 3, 4, 5);
  expectCoord(g3x_Mat_x_Point(g3x_Mat_x_Mat(S, T), P), 4, 6, 8);
  expectCoord(g3x_Mat_x_Point(g3x_Mat_x_Mat(T, R), P), 0, 3, 4);
  expectCoord(g3x_Mat_x_Point(g3x_Mat_x_Mat(R, T), P), -3, 2, 4);
  // T·S as a matrix: the scaled diagonal, the translation unchanged in column 3.
  const G3Xhmat TS = g3x_Mat_x_Mat(T, S);
  EXPECT_EQ(TS.m[0], 2);
  EXPECT_EQ(TS.m[12], 1);
  EXPECT_EQ(TS.m[14], 3);
  // Identity is neutral; the product is associative.
  const G3Xhmat M = courseMatrix();
  expectMat(g3x_Mat_x_Mat(g3x_Identity(), M), M);
  expectMat(g3x_Mat_x_Mat(M, g3x_Identity()), M);
  const G3Xhmat A = g3x_Mat_x_Mat(g3x_RotationY(0.5), T), B = g3x_Mat_x_Mat(S, g3x_RotationX(1.2));
  expectMat(g3x_Mat_x_Mat(g3x_Mat_x_Mat(A, B), M), g3x_Mat_x_Mat(A, g3x_Mat_x_Mat(B, M)));
  // Applying A·B to a point is applying B then A.
  const G3Xpoint Q = g3x_Point(0.3, -1.7, 2.2);
  const G3Xpoint ab = g3x_Mat_x_Point(g3x_Mat_x_Mat(A, B), Q);
  const G3Xpoint seq = g3x_Mat_x_Point(A, g3x_Mat_x_Point(B, Q));
  expectCoord(ab, seq.x, seq.y, seq.z);
}

TEST(G3xTransfo, PointsMoveVectorsDoNot) {
  const G3Xhmat T = g3x_Translation3d(1, 2, 3);
  expectCoord(g3x_Mat_x_Point(T, g3x_Point(1, 1, 1)), 2, 3, 4);
  expectCoord(g3x_Mat_x_Vector(T, g3x_Vector3d(1, 1, 1)), 1, 1, 1);
  expectCoord(g3x_Mat_x_Coord3d(T, 1, 1, 1, 1.0), 2, 3, 4);
  expectCoord(g3x_Mat_x_Coord3d(T, 1, 1, 1, 0.0), 1, 1, 1);
  expectCoord(g3x_Mat_x_Coord3d(T, 1, 1, 1, 2.0), 3, 5, 7);  // linear in delta
  const G3Xhmat M = courseMatrix();
  const G3Xpoint P = g3x_Point(0.5, -1, 2);
  const G3Xcoord viaPoint = g3x_Mat_x_Point(M, P), viaCoord = g3x_Mat_x_Coord3d(M, 0.5, -1, 2, 1);
  expectCoord(viaPoint, viaCoord.x, viaCoord.y, viaCoord.z, 0.0);
  // Point = vector + translation column.
  const G3Xvector v = g3x_Mat_x_Vector(M, P);
  expectCoord(viaPoint, v.x + M.m[12], v.y + M.m[13], v.z + M.m[14]);
}

TEST(G3xTransfo, InvertRoundTrip) {
  const G3Xhmat M = courseMatrix();
  G3Xhmat Mi;
  ASSERT_TRUE(g3x_Mat_Invert(M, &Mi));
  expectMat(g3x_Mat_x_Mat(M, Mi), g3x_Identity(), 1e-12);
  expectMat(g3x_Mat_x_Mat(Mi, M), g3x_Identity(), 1e-12);
  const G3Xpoint P = g3x_Point(0.3, 4, -2);
  const G3Xpoint back = g3x_Mat_x_Point(Mi, g3x_Mat_x_Point(M, P));
  expectCoord(back, P.x, P.y, P.z);
  // Closed forms: the inverse of a translation, a scaling, a rotation.
  ASSERT_TRUE(g3x_Mat_Invert(g3x_Translation3d(1, 2, 3), &Mi));
  expectMat(Mi, g3x_Translation3d(-1, -2, -3));
  ASSERT_TRUE(g3x_Mat_Invert(g3x_Homothetie3d(2, 4, -0.5), &Mi));
  expectMat(Mi, g3x_Homothetie3d(0.5, 0.25, -2));
  ASSERT_TRUE(g3x_Mat_Invert(g3x_RotationY(0.8), &Mi));
  expectMat(Mi, g3x_RotationY(-0.8));
  // A permutation (zero diagonal) needs pivoting.
  G3Xhmat Pm = g3x_Homothetie3d(0, 0, 0);
  Pm.m[a01] = 1, Pm.m[a12] = 1, Pm.m[a20] = 1;
  ASSERT_TRUE(g3x_Mat_Invert(Pm, &Mi));
  expectMat(Mi, g3x_FormatGLmat(Pm));       // orthogonal: inverse = transpose
  EXPECT_TRUE(g3x_Mat_Invert(M, nullptr));  // only the test
}

TEST(G3xTransfo, InvertRefusesSingularMatrices) {
  G3Xhmat Mi = g3x_Translation3d(7, 7, 7);
  const G3Xhmat before = Mi;
  EXPECT_FALSE(g3x_Mat_Invert(g3x_Homothetie3d(1, 0, 1), &Mi));
  expectMat(Mi, before, 0.0);  // untouched
  G3Xhmat Z;
  for (double& v : Z.m) v = 0;
  EXPECT_FALSE(g3x_Mat_Invert(Z, &Mi));
  // Rank 3 through a linear dependency between columns.
  G3Xhmat D = g3x_Identity();
  D.m[a02] = 1, D.m[a12] = 1, D.m[a22] = 0;  // column 2 = column 0 + column 1
  D.m[a00] = 1, D.m[a11] = 1;
  EXPECT_FALSE(g3x_Mat_Invert(D, &Mi));
  expectMat(Mi, before, 0.0);
}

TEST(G3xTransfo, PrintAndTranspose) {
  G3Xhmat T = g3x_Translation3d(1, 2, 3);
  T.m[a10] = -0.5;
  testing::internal::CaptureStdout();
  g3x_Mat_print(T);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(out,
            "|1.000000\t0.000000\t0.000000\t1.000000|\n"
            "|-0.500000\t1.000000\t0.000000\t2.000000|\n"
            "|0.000000\t0.000000\t1.000000\t3.000000|\n"
            "|0.000000\t0.000000\t0.000000\t1.000000|\n");
  const G3Xhmat Tt = g3x_FormatGLmat(T);
  EXPECT_EQ(Tt.m[3], 1);  // the translation goes to the last row
  EXPECT_EQ(Tt.m[7], 2);
  EXPECT_EQ(Tt.m[11], 3);
  EXPECT_EQ(Tt.m[12], 0);
  EXPECT_EQ(Tt.m[4], -0.5);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(Tt.m[4 * j + i], T.m[4 * i + j]);
  expectMat(g3x_FormatGLmat(Tt), T, 0.0);
}

// ---------------------------------------------------------------------------------------------
// g3x_colors.h
// ---------------------------------------------------------------------------------------------

// The named colours are usable in C++ constant expressions.
static_assert(G3Xr.r == 1.f && G3Xr.g == 0.f && G3Xr.a == 0.f, "G3Xr");
static_assert(G3Xgd.g == 0.12f && G3Xgd.r == 0.06f && G3Xr_a.a == 0.75f, "suffixes");

TEST(G3xColors, NamedColours) {
  expectColor(G3Xw, 1, 1, 1, 0);
  expectColor(G3Xr, 1, 0, 0, 0);
  expectColor(G3Xo, 1, 0.5f, 0, 0);
  expectColor(G3Xy, 1, 1, 0, 0);
  expectColor(G3Xg, 0, 1, 0, 0);
  expectColor(G3Xc, 0, 1, 1, 0);
  expectColor(G3Xb, 0, 0, 1, 0);
  expectColor(G3Xm, 1, 0, 1, 0);
  expectColor(G3Xk, 0, 0, 0, 0);
  // libg3x 6d's intensity levels a/b/c/d: a channel at 1 becomes .75/.50/.25/.12, one at 0
  // becomes 0/.12/.12/.06 (its table, value for value).
  expectColor(G3Xra, 0.75f, 0, 0, 0);
  expectColor(G3Xrb, 0.50f, 0.12f, 0.12f, 0);
  expectColor(G3Xgd, 0.06f, 0.12f, 0.06f, 0);
  expectColor(G3Xwb, 0.5f, 0.5f, 0.5f, 0);
  expectColor(G3Xwd, 0.12f, 0.12f, 0.12f, 0);
  expectColor(G3Xcc, 0.12f, 0.25f, 0.25f, 0);
  expectColor(G3Xmd, 0.12f, 0.06f, 0.12f, 0);
  // Alpha suffixes _a/_b/_c = alpha .75/.5/.25, also after an intensity suffix.
  expectColor(G3Xr_a, 1, 0, 0, 0.75f);
  expectColor(G3Xb_b, 0, 0, 1, 0.5f);
  expectColor(G3Xg_c, 0, 1, 0, 0.25f);
  expectColor(G3Xk_a, 0, 0, 0, 0.75f);
  expectColor(G3Xo_c, 1, 0.5f, 0, 0.25f);
  expectColor(G3Xya_b, 0.75f, 0.75f, 0, 0.5f);
  expectColor(G3Xwd_c, 0.12f, 0.12f, 0.12f, 0.25f);
  // Every colour with levels, every suffix.
  const G3Xcolor base[] = {G3Xw, G3Xr, G3Xy, G3Xg, G3Xc, G3Xb, G3Xm};
  const G3Xcolor a[] = {G3Xwa, G3Xra, G3Xya, G3Xga, G3Xca, G3Xba, G3Xma};
  const G3Xcolor b[] = {G3Xwb, G3Xrb, G3Xyb, G3Xgb, G3Xcb, G3Xbb, G3Xmb};
  const G3Xcolor c[] = {G3Xwc, G3Xrc, G3Xyc, G3Xgc, G3Xcc, G3Xbc, G3Xmc};
  const G3Xcolor d[] = {G3Xwd, G3Xrd, G3Xyd, G3Xgd, G3Xcd, G3Xbd, G3Xmd};
  const G3Xcolor ta[] = {G3Xw_a, G3Xr_a, G3Xy_a, G3Xg_a, G3Xc_a, G3Xb_a, G3Xm_a};
  const G3Xcolor tb[] = {G3Xw_b, G3Xr_b, G3Xy_b, G3Xg_b, G3Xc_b, G3Xb_b, G3Xm_b};
  const G3Xcolor tc[] = {G3Xw_c, G3Xr_c, G3Xy_c, G3Xg_c, G3Xc_c, G3Xb_c, G3Xm_c};
  const G3Xcolor bd_c[] = {G3Xwd_c, G3Xrd_c, G3Xyd_c, G3Xgd_c, G3Xcd_c, G3Xbd_c, G3Xmd_c};
  for (int i = 0; i < 7; ++i) {
    const G3Xcolor B = base[i];
    const struct {
      G3Xcolor got;
      float hi, lo;
    } levels[] = {{a[i], .75f, 0.f}, {b[i], .50f, .12f}, {c[i], .25f, .12f}, {d[i], .12f, .06f}};
    auto level = [](float channel, float hi, float lo) { return channel == 1.f ? hi : lo; };
    for (const auto& l : levels)
      expectColor(l.got, level(B.r, l.hi, l.lo), level(B.g, l.hi, l.lo), level(B.b, l.hi, l.lo), 0,
                  0);
    expectColor(ta[i], B.r, B.g, B.b, .75f, 0);
    expectColor(tb[i], B.r, B.g, B.b, .5f, 0);
    expectColor(tc[i], B.r, B.g, B.b, .25f, 0);
    expectColor(bd_c[i], d[i].r, d[i].g, d[i].b, .25f, 0);
  }
}

TEST(G3xColors, Arithmetic) {
  const G3Xcolor c = {0.2f, 0.4f, 0.8f, 0.5f}, m = {0.5f, 0.25f, 1.0f, 0.5f};
  expectColor(g3x_mapscal4(c, 0.5f), 0.1f, 0.2f, 0.4f, 0.25f);  // alpha scaled too (libg3x)
  expectColor(g3x_mapscal4(G3Xo, 2.0f), 2, 1, 0, 0);            // no clamping
  expectColor(g3x_mapvect4(c, m), 0.1f, 0.1f, 0.8f, 0.25f);
  expectColor(g3x_Color_NegRGB(c), 0.8f, 0.6f, 0.2f, 0.5f);
  expectColor(g3x_Color_NegRGB(G3Xr_a), 0, 1, 1, 0.75f);
  expectColor(g3x_Color_NegRGBA(G3Xr_a), 0, 1, 1, 0.25f);
  EXPECT_NEAR(g3x_ColorDist(c, m), 0.3, 1e-6);  // |0.2-0.5| is the largest
  EXPECT_EQ(g3x_ColorDist(G3Xr, G3Xr_a), 0.0);  // RGB only: alpha does not count
  EXPECT_NEAR(g3x_ColorDist(G3Xw, G3Xk), 1.0, 1e-6);
  EXPECT_EQ(g3x_ColorDist(G3Xo, G3Xo), 0.0);
}

TEST(G3xColors, KnownHues) {
  expectColor(g3x_hsva_rgba_4f(0.f, 1, 1, 0.3f), 1, 0, 0, 0.3f);    // red
  expectColor(g3x_hsva_rgba_4f(1.f / 6, 1, 1, 0), 1, 1, 0, 0);      // yellow
  expectColor(g3x_hsva_rgba_4f(1.f / 3, 1, 1, 0), 0, 1, 0, 0);      // green
  expectColor(g3x_hsva_rgba_4f(0.5f, 1, 1, 0), 0, 1, 1, 0);         // cyan
  expectColor(g3x_hsva_rgba_4f(2.f / 3, 1, 1, 0), 0, 0, 1, 0);      // blue
  expectColor(g3x_hsva_rgba_4f(5.f / 6, 1, 1, 0), 1, 0, 1, 0);      // magenta
  expectColor(g3x_hsva_rgba_4f(1.f, 1, 1, 0), 1, 0, 0, 0);          // red again
  expectColor(g3x_hsva_rgba_4f(1.f / 12, 1, 1, 0), 1, 0.5f, 0, 0);  // orange
  expectColor(g3x_hsva_rgba_4f(0.25f, 0.5f, 0.8f, 1), 0.6f, 0.8f, 0.4f, 1);
  expectColor(g3x_hsva_rgba_4f(0.7f, 0, 0.4f, 1), 0.4f, 0.4f, 0.4f, 1);  // s = 0: grey
  expectColor(g3x_hsva_rgba_4f(0.7f, 1, 0, 1), 0, 0, 0, 1);              // v = 0: black
  const G3Xcolor hsva = {2.f / 3, 0.5f, 0.6f, 0.25f};
  const G3Xcolor viaV = g3x_hsva_rgba_4fv(hsva), via4 = g3x_hsva_rgba_4f(2.f / 3, .5f, .6f, .25f);
  expectColor(viaV, via4.r, via4.g, via4.b, via4.a, 0);
  expectColor(viaV, 0.3f, 0.3f, 0.6f, 0.25f);
  expectColor(g3x_h110_rgba_1f(0.f), 1, 0, 0, 0);
  expectColor(g3x_h110_rgba_1f(1.f / 3), 0, 1, 0, 0);
  expectColor(g3x_h110_rgba_1f(2.f / 3), 0, 0, 1, 0);
  expectColor(g3x_h110_rgba_1f(0.75f), 0.5f, 0, 1, 0);

  expectColor(g3x_rgba_hsva_4fv(G3Xr_a), 0, 1, 1, 0.75f);
  expectColor(g3x_rgba_hsva_4fv(G3Xg), 1.f / 3, 1, 1, 0);
  expectColor(g3x_rgba_hsva_4fv(G3Xb), 2.f / 3, 1, 1, 0);
  expectColor(g3x_rgba_hsva_4fv(G3Xo), 1.f / 12, 1, 1, 0);
  expectColor(g3x_rgba_hsva_4fv(G3Xm), 5.f / 6, 1, 1, 0);
  expectColor(g3x_rgba_hsva_4fv(G3Xrb), 0, 0.76f, 0.5f, 0);  // (.5, .12, .12): s = .38 / .5
  expectColor(g3x_rgba_hsva_4fv(G3Xwb), 0, 0, 0.5f, 0);      // grey: h = s = 0
  expectColor(g3x_rgba_hsva_4fv(G3Xk), 0, 0, 0, 0);
  expectColor(g3x_rgba_hsva_4fv({0.6f, 0.8f, 0.4f, 1}), 0.25f, 0.5f, 0.8f, 1);
}

TEST(G3xColors, HsvRoundTrips) {
  // RGB -> HSV -> RGB on a grid (greys included).
  for (int r = 0; r <= 4; ++r)
    for (int g = 0; g <= 4; ++g)
      for (int b = 0; b <= 4; ++b) {
        const G3Xcolor c = {r / 4.f, g / 4.f, b / 4.f, 0.5f};
        const G3Xcolor hsv = g3x_rgba_hsva_4fv(c);
        EXPECT_GE(hsv.r, 0.f);
        EXPECT_LT(hsv.r, 1.f);
        const G3Xcolor back = g3x_hsva_rgba_4fv(hsv);
        expectColor(back, c.r, c.g, c.b, c.a, 1e-6f);
      }
  // HSV -> RGB -> HSV where the hue is defined (s > 0, v > 0).
  for (int h = 0; h < 12; ++h)
    for (float s : {0.25f, 0.5f, 1.f})
      for (float v : {0.3f, 1.f}) {
        const G3Xcolor rgb = g3x_hsva_rgba_4f(h / 12.f, s, v, 0.f);
        expectColor(g3x_rgba_hsva_4fv(rgb), h / 12.f, s, v, 0.f, 1e-5f);
      }
}

TEST(G3xColors, ColourMaps) {
  G3Xcolor map[8];
  g3x_ColorMapHSV360(map, 6);
  expectColor(map[0], 1, 0, 0, 0);
  expectColor(map[1], 1, 1, 0, 0);
  expectColor(map[2], 0, 1, 0, 0);
  expectColor(map[3], 0, 1, 1, 0);
  expectColor(map[4], 0, 0, 1, 0);
  expectColor(map[5], 1, 0, 1, 0);
  g3x_ColorMapHSV360(map, 4);  // 0, 90, 180, 270 degrees
  expectColor(map[1], 0.5f, 1, 0, 0);
  expectColor(map[3], 0.5f, 0, 1, 0);

  map[0] = G3Xw;
  g3x_ColorMapHSV360(map, 0);  // nothing written
  expectColor(map[0], 1, 1, 1, 0);

  // libg3x's ramp maps: h = 6 i / n, sector k = (int)h, x = (h - k)^2 (times v).
  g3x_ColorMapHSV360_va(map, 3, 0.5f, 0.25f);  // h = 0, 2, 4: x = 0
  expectColor(map[0], 0.5f, 0, 0, 0.25f);
  expectColor(map[1], 0, 0.5f, 0, 0.25f);
  expectColor(map[2], 0, 0, 0.5f, 0.25f);
  g3x_ColorMapHSV360_va(map, 4, 1.f, 0.f);  // h = 0, 1.5, 3, 4.5: x = 0, .25, 0, .25
  expectColor(map[1], 0.75f, 1, 0, 0);      // (1 - x, 1, 0)
  expectColor(map[2], 0, 1, 1, 0);          // (0, 1 - x, 1)
  expectColor(map[3], 0.25f, 0, 1, 0);      // (x, 0, 1)

  // _interv: h = 6 (min + (i / (n max) - min)), min cancels (libg3x's formula).
  g3x_ColorMapHSV360_interv(map, 2, 1.f / 3, 2.f / 3);  // h = 0, 4.5
  expectColor(map[0], 1, 0, 0, 0);
  expectColor(map[1], 0.25f, 0, 1, 0, 1e-5f);
  g3x_ColorMapHSV360_interv(map, 5, 0.f, 1.f);  // h = 1.2 for i = 1: x = .04 in sector 1
  expectColor(map[1], 0.96f, 1, 0, 0, 1e-5f);

  // _modulate: x replaced by mod_func(x).
  g3x_ColorMapHSV360_modulate(map, 4, [](float x) { return std::sqrt(x); });
  expectColor(map[0], 1, 0, 0, 0);
  expectColor(map[1], 0.5f, 1, 0, 0);  // x = sqrt(.25)
  expectColor(map[2], 0, 1, 1, 0);
  expectColor(map[3], 0.5f, 0, 1, 0);

  g3x_SetIndexColor(map, 2, G3Xo_b);
  expectColor(map[2], 1, 0.5f, 0, 0.5f);
}

// ---------------------------------------------------------------------------------------------
// g3x_quaternions.h
// ---------------------------------------------------------------------------------------------

TEST(G3xQuaternions, AlgebraAndRotations) {
  const G3Xquat i = g3x_QuatSet4(0, 1, 0, 0), j = g3x_QuatSet4(0, 0, 1, 0);
  const G3Xquat k = g3x_QuatProd(i, j);  // Hamilton: i j = k, j i = -k, i i = -1
  EXPECT_DOUBLE_EQ(k.r, 0);
  expectCoord(k.v, 0, 0, 1);
  expectCoord(g3x_QuatProd(j, i).v, 0, 0, -1);
  EXPECT_DOUBLE_EQ(g3x_QuatProd(i, i).r, -1);
  const G3Xquat q = g3x_QuatSet(2, g3x_Vector3d(1, -2, 2));  // |q| = sqrt(13)
  EXPECT_DOUBLE_EQ(g3x_QuatSqrNorm(q), 13);
  EXPECT_DOUBLE_EQ(g3x_QuatNorm(g3x_QuatNormalize(q)), 1);
  const G3Xquat one = g3x_QuatProd(q, g3x_QuatInv(q));  // q q^-1 = 1
  EXPECT_NEAR(one.r, 1, kEps);
  expectCoord(one.v, 0, 0, 0);
  EXPECT_DOUBLE_EQ(g3x_QuatAdd(q, g3x_QuatConj(q)).r, 4);
  expectCoord(g3x_QuatScalMap(q, 0.5).v, 0.5, -1, 1);
  // A quarter turn about z takes x to y; the matrix does the same to points.
  expectCoord(g3x_AxeRadRot2(g3x_Vector3d(0, 0, 3), PI / 2, g3x_Point(1, 0, 0)), 0, 1, 0);
  const G3Xquat r = g3x_QuatAlign(g3x_Vector3d(2, 0, 0), g3x_Vector3d(0, 0, 5));  // x onto z
  expectCoord(g3x_QuatRot2(r, g3x_Point(1, 0, 0)), 0, 0, 1);
  expectCoord(g3x_Mat_x_Point(g3x_QuatToHmat2(r), g3x_Point(1, 0, 0)), 0, 0, 1);
  expectCoord(g3x_QuatRot2(g3x_QuatAlign(g3x_Vector3d(1, 0, 0), g3x_Vector3d(-1, 0, 0)),
                           g3x_Point(1, 0, 0)),
              -1, 0, 0);
  // 6d's by-value forms: callable, nothing comes back.
  G3Xcoord dest = g3x_Point(7, 7, 7);
  g3x_QuatRot(r, g3x_Point(1, 0, 0), dest);
  g3x_AxeRadRot(g3x_Vector3d(0, 0, 1), 1.0, g3x_Point(1, 0, 0), dest);
  G3Xhmat M = g3x_Identity();
  g3x_QuatToHmat(r, M);
  g3x_QuatIdentity(r);
  expectCoord(dest, 7, 7, 7);
  EXPECT_EQ(M.m[a01], 0.0);
}
