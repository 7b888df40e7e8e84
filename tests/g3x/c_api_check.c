/* Compile-only check of the libg3x compatibility headers from C (C99 and C11): uses every
 * function and macro that g3x_types.h, g3x_geom.h, g3x_transfo.h and g3x_colors.h declare, the
 * way a student's C program would. Not linked or run. Check with
 *   gcc -std=c99 -Wall -Wextra -pedantic -fsyntax-only -Iinclude tests/g3x/c_api_check.c
 *   gcc -std=c11 -Wall -Wextra -pedantic -fsyntax-only -Iinclude tests/g3x/c_api_check.c */
#include <g3x/g3x_colors.h>
#include <g3x/g3x_geom.h>
#include <g3x/g3x_pnm.h>
#include <g3x/g3x_quaternions.h>
#include <g3x/g3x_tools.h>
#include <g3x/g3x_transfo.h>
#include <g3x/g3x_types.h> /* twice: the include guards hold */
#include <stdio.h>
#include <stdlib.h>

/* --- g3x_types.h --------------------------------------------------------------------------- */
static double types_check(double x) {
  bool ok = true;
  double s = PI + x * DegToRad + x * RadToDeg + SQR(x + 1.0) + PI_2 + PI_4 + Racin2 + ZERO;
  uchar c = 1;
  ushort h = 2;
  uint u = 3;
  ulint l = 4;
  s += c + h + u + l;
  s += MIN(x, 1.0) + MAX(x, 1.0) + MIN3(x, 1.0, 2.0) + MAX3(x, 1.0, 2.0) + CLIP(0.0, x, 1.0);
  if (G3Xiszero(x)) ok = false;
  return ok ? s : -s;
}

/* --- g3x_geom.h ---------------------------------------------------------------------------- */
static double geom_check(void) {
  G3Xpoint A = g3x_Point(0., 0., 0.), B = g3x_Point(1., 0., 0.), C = (G3Xpoint){0., 1., 0.};
  G3Xvector U = g3x_Vector3d(1., 2., 3.), V = g3x_Vector(A, B), W = g3x_Vector2p(B, C);
  G3Xcoord any = g3x_RandomVector(1.);
  double s = 0.;
  U = g3x_AddVect(U, V);
  U = g3x_SubVect(U, W);
  A = g3x_Milieu(A, B);
  A = g3x_Baryc3(A, B, C);
  U = g3x_mapscal3(U, 2.);
  U = g3x_mapvect3(U, V);
  s += g3x_ProdScal(U, V) + g3x_ProdScal3P(A, B, C);
  W = g3x_ProdVect(U, V);
  W = g3x_ProdVect3P(A, B, C);
  W = g3x_NormalVector(U);
  W = g3x_NormalVector2P(A, B);
  W = g3x_ProdVect2P1V(A, B, U);
  W = g3x_ProdVect1V2P(U, A, B);
  s += g3x_ProdScal2P1V(A, B, U);
  s +=
      g3x_Idxcos(3) + g3x_Idxsin(3) + g3x_Radcos(s) + g3x_Radsin(s) + g3x_Degcos(s) + g3x_Degsin(s);
  s += G3Xsqrdist(A, B) + G3Xdist(A, B) + G3Xsqrnorm(U) + G3Xnorm(U) + G3Xprodscal(U, V);
  U = G3Xmilieu(A, B);
  U = G3Xdefvector(A, B);
  U = G3Xaddvector(U, V);
  U = G3Xdifvector(U, V);
  U = G3Xmulvector(U, 2);
  A = G3Xpointplusvector(A, U);
  if (!g3x_InitTrigonometric()) s = 0;
  s += g3x_Normalize(&W) + g3x_SqrNorm(W) + g3x_Norm(W) + g3x_SqrDist(A, B) + g3x_Dist(A, B);
  s += g3x_NormL2(U) + g3x_CosVect(U, V) + g3x_SinVect(U, V) + any.x + any.y + any.z;
  g3x_Normal3dv(W);
  g3x_Vertex3dv(A);
  g3x_Vertex3dv((G3Xpoint){1., 2., 3.});
  return s + W.x;
}

/* --- g3x_transfo.h ------------------------------------------------------------------------- */
static const int indices[] = {
    a00, a10, a20, a30, a01, a11, a21, a31, a02, a12, a22, a32, a03, a13, a23, a33,
    c00, c10, c20, c30, c01, c11, c21, c31, c02, c12, c22, c32, c03, c13, c23, c33,
};

static bool transfo_check(void) {
  G3Xhmat M = g3x_Identity(), Mi;
  G3Xvector t = {1., 2., 3.};
  G3Xpoint P;
  G3Xvector V;
  G3Xcoord Q;
  M = g3x_Mat_x_Mat(g3x_Translation1v(t), M);
  M = g3x_Mat_x_Mat(g3x_Translation3d(1., 2., 3.), M);
  M = g3x_Mat_x_Mat(g3x_Homothetie1v(t), M);
  M = g3x_Mat_x_Mat(g3x_Homothetie3d(1., 2., 3.), M);
  M = g3x_Mat_x_Mat(g3x_RotationX(30. * DegToRad), M);
  M = g3x_Mat_x_Mat(g3x_RotationY(0.5), M);
  M = g3x_Mat_x_Mat(g3x_RotationZ(PI / 4), M);
  P = g3x_Mat_x_Point(M, (G3Xpoint){0., 0., 0.});
  V = g3x_Mat_x_Vector(M, t);
  Q = g3x_Mat_x_Coord3d(M, P.x, V.y, 1., 0.);
  Q = g3x_Mat_x_Coord2d(M, Q.x, Q.y, Q.z, 1.);
  M.m[a03] += Q.x;
  M.m[c23] += (double)indices[0];
  g3x_Mat_print(M);
  M = g3x_FormatGLmat(M);
  return g3x_Mat_Invert(M, &Mi);
}

static float half(float x) { return 0.5f * x; }

/* --- g3x_quaternions.h --------------------------------------------------------------------- */
static double quaternions_check(void) {
  G3Xquat q = g3x_QuatSet(1., (G3Xvector){0., 0., 1.}), p = g3x_QuatSet4(0., 1., 0., 0.);
  G3Xhmat M = g3x_Identity();
  G3Xcoord c = {1., 2., 3.};
  q = g3x_QuatNormalize(g3x_QuatAdd(q, g3x_QuatProd(p, g3x_QuatConj(q))));
  q = g3x_QuatInv(g3x_QuatScalMap(q, 2.));
  g3x_QuatIdentity(q);
  g3x_QuatToHmat(q, M);
  M = g3x_QuatToHmat2(q);
  g3x_QuatPrint(q);
  g3x_QuatRot(q, c, c);
  g3x_AxeRadRot(c, 1., c, c);
  c = g3x_QuatRot2(q, c);
  c = g3x_AxeRadRot2(c, 1., c);
  q = g3x_QuatAlign(c, (G3Xvector){0., 0., 1.});
  return g3x_QuatNorm(q) + g3x_QuatSqrNorm(p) + M.m[0] + c.x;
}

/* --- g3x_pnm.h ---------------------------------------------------------------------------- */
static int pnm_check(void) {
  G3Xpnm* img = NULL;
  char comment[] = "";
  int ok = g3x_PnmAlloc(&img, 4, 4, 3, 256) && g3x_PnmWrite(img, "/dev/null", '6', comment);
  ok = ok && !g3x_PnmRead(&img, "/nonexistent.ppm", G3X_NO_MPEG_SETUP);
  ok = ok && !g3x_ImageRead(&img, "/nonexistent.png", G3X_MPEG_SETUP, G3X_NO_RELOAD);
  return ok + g3x_PnmFree(&img);
}

/* --- g3x_tools.h --------------------------------------------------------------------------- */
static double tools_check(void) {
  G3Xclock c;
  g3x_GetTime(&c);
  printf("%s %s\n", g3x_ProcTimer(false), g3x_Chrono(true));
  return g3x_Rand_Percent(1., .1) + g3x_Rand_Delta(0., 1.) + g3x_Rand_MinMax(0., 1.) + c.hh +
         g3x_tempo(0.);
}

/* --- g3x_colors.h -------------------------------------------------------------------------- */
static double colors_check(void) {
  G3Xcolor all[] = {
      G3Xw,    G3Xr,    G3Xo,    G3Xy,    G3Xg,    G3Xc,    G3Xb,    G3Xm,    G3Xk,    G3Xwa,
      G3Xra,   G3Xya,   G3Xga,   G3Xca,   G3Xba,   G3Xma,   G3Xwb,   G3Xrb,   G3Xyb,   G3Xgb,
      G3Xcb,   G3Xbb,   G3Xmb,   G3Xwc,   G3Xrc,   G3Xyc,   G3Xgc,   G3Xcc,   G3Xbc,   G3Xmc,
      G3Xwd,   G3Xrd,   G3Xyd,   G3Xgd,   G3Xcd,   G3Xbd,   G3Xmd,   G3Xw_a,  G3Xr_a,  G3Xo_a,
      G3Xy_a,  G3Xg_a,  G3Xc_a,  G3Xb_a,  G3Xm_a,  G3Xk_a,  G3Xwa_a, G3Xra_a, G3Xya_a, G3Xga_a,
      G3Xca_a, G3Xba_a, G3Xma_a, G3Xwb_a, G3Xrb_a, G3Xyb_a, G3Xgb_a, G3Xcb_a, G3Xbb_a, G3Xmb_a,
      G3Xwc_a, G3Xrc_a, G3Xyc_a, G3Xgc_a, G3Xcc_a, G3Xbc_a, G3Xmc_a, G3Xwd_a, G3Xrd_a, G3Xyd_a,
      G3Xgd_a, G3Xcd_a, G3Xbd_a, G3Xmd_a, G3Xw_b,  G3Xr_b,  G3Xo_b,  G3Xy_b,  G3Xg_b,  G3Xc_b,
      G3Xb_b,  G3Xm_b,  G3Xk_b,  G3Xwa_b, G3Xra_b, G3Xya_b, G3Xga_b, G3Xca_b, G3Xba_b, G3Xma_b,
      G3Xwb_b, G3Xrb_b, G3Xyb_b, G3Xgb_b, G3Xcb_b, G3Xbb_b, G3Xmb_b, G3Xwc_b, G3Xrc_b, G3Xyc_b,
      G3Xgc_b, G3Xcc_b, G3Xbc_b, G3Xmc_b, G3Xwd_b, G3Xrd_b, G3Xyd_b, G3Xgd_b, G3Xcd_b, G3Xbd_b,
      G3Xmd_b, G3Xw_c,  G3Xr_c,  G3Xo_c,  G3Xy_c,  G3Xg_c,  G3Xc_c,  G3Xb_c,  G3Xm_c,  G3Xk_c,
      G3Xwa_c, G3Xra_c, G3Xya_c, G3Xga_c, G3Xca_c, G3Xba_c, G3Xma_c, G3Xwb_c, G3Xrb_c, G3Xyb_c,
      G3Xgb_c, G3Xcb_c, G3Xbb_c, G3Xmb_c, G3Xwc_c, G3Xrc_c, G3Xyc_c, G3Xgc_c, G3Xcc_c, G3Xbc_c,
      G3Xmc_c, G3Xwd_c, G3Xrd_c, G3Xyd_c, G3Xgd_c, G3Xcd_c, G3Xbd_c, G3Xmd_c,
  };

  G3Xcolor map[16];
  G3Xcolor c = G3Xr, hsv;
  double d;
  g3x_Color3fv(c);
  g3x_Color3v(c);
  g3x_Color4fv(G3Xb_a);
  c = g3x_mapscal4(c, 0.5f);
  c = g3x_mapvect4(c, G3Xwa);
  c = g3x_Color_NegRGB(c);
  c = g3x_Color_NegRGBA(c);
  d = g3x_ColorDist(c, G3Xo);
  hsv = g3x_rgba_hsva_4fv(c);
  c = g3x_hsva_rgba_4fv(hsv);
  c = g3x_hsva_rgba_4f(0.5f, 1.f, 1.f, 0.f);
  c = g3x_h110_rgba_1f(1.f / 3.f);
  g3x_ColorMapHSV360(map, 16);
  g3x_ColorMapHSV360_va(map, 16, 0.5f, 0.f);
  g3x_ColorMapHSV360_interv(map, 16, 0.f, 0.5f);
  g3x_ColorMapHSV360_modulate(map, 16, half);
  g3x_SetIndexColor(map, 3, G3Xk);
  return d + c.r + map[3].g + all[0].b + G3Xr.r + G3Xgd.g;
}

int main(void) {
  printf("%f %f %d %f %f\n", types_check(0.5), geom_check(), (int)transfo_check(), colors_check(),
         tools_check() + quaternions_check() + pnm_check());
  return EXIT_SUCCESS;
}
