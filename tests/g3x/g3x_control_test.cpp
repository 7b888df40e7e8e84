// The libg3x layer without a window: camera forms, light, controls and key bookkeeping.

#include <gtest/gtest.h>

#include <cmath>

#include "g3x/g3x.h"

namespace {
void nothing() {}
}  // namespace

TEST(G3xCamera, SixDAndSixEFormsOfSetCameraSpheric) {
  g3x_InitWindow(const_cast<char*>("test"), 64, 48);
  // 6d, 4 arguments: the position is about the origin, whatever the target.
  g3x_SetCameraSpheric(0.0, 0.0, 3.0, (G3Xpoint){1.0, 2.0, 0.0});
  G3Xcamera* c = g3x_GetCamera();
  EXPECT_DOUBLE_EQ(c->pos->x, 3.0);
  EXPECT_DOUBLE_EQ(c->pos->y, 0.0);
  EXPECT_DOUBLE_EQ(c->tar->y, 2.0);
  // 6e, 3 arguments: about the current target.
  g3x_SetCameraSpheric(0.5 * PI, 0.0, 2.0);
  EXPECT_NEAR(c->pos->x, 1.0, 1e-12);
  EXPECT_NEAR(c->pos->y, 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(c->dist, 2.0);
  EXPECT_DOUBLE_EQ(c->upv.z, 1.0);
  g3x_SetCameraSpheric(0.0, 2.0, 1.0);  // past the pole: up flips
  EXPECT_DOUBLE_EQ(c->upv.z, -1.0);
  // g3x_SetPerspective(fovy, far, near), libg3x's real meaning.
  g3x_SetPerspective(40., 100., 1.);
  EXPECT_DOUBLE_EQ(c->near, 40.0);
  EXPECT_DOUBLE_EQ(c->far, 100.0);
  EXPECT_DOUBLE_EQ(c->open, 1.0);
}

TEST(G3xLight, DefaultsAndSetters) {
  g3x_InitWindow(const_cast<char*>("test"), 64, 48);
  G3Xlight* l = g3x_GetLight();
  // libg3x's default: (π/4, π/4, 10) ≈ (5, 5, 7.07), white, steps 0.125.
  EXPECT_NEAR(l->pos.x, 5.0, 1e-12);
  EXPECT_NEAR(l->pos.z, 10.0 * std::sqrt(0.5), 1e-12);
  EXPECT_FLOAT_EQ(l->diff.g, 1.0f);
  EXPECT_FLOAT_EQ(l->diff.a, 0.0f);
  EXPECT_DOUBLE_EQ(l->dx, 0.125);
  g3x_SetLightPosition(1, 2, 3);
  EXPECT_DOUBLE_EQ(l->pos.y, 2.0);
  EXPECT_NEAR(l->dist, 10.0, 1e-12);  // SetLightPosition leaves θ/φ/dist, as libg3x
  g3x_SetLightAmbient(0.5, 0.25, 0.125);
  EXPECT_FLOAT_EQ(l->ambi.b, 0.125f);
}

TEST(G3xControls, KeysAndParameters) {
  EXPECT_FALSE(g3x_SetKeyAction('x', nothing, "reserved"));
  EXPECT_FALSE(g3x_SetKeyAction(' ', nothing, "reserved"));
  EXPECT_TRUE(g3x_SetKeyAction('q', nothing, "first"));
  EXPECT_FALSE(g3x_SetKeyAction('q', nothing, "twice"));
  EXPECT_FALSE(g3x_SetKeyAction('w', nullptr, "null"));
  EXPECT_FALSE(g3x_SetSpecialKeyAction(GLUT_KEY_F11, nothing, "reserved"));
  EXPECT_TRUE(g3x_SetSpecialKeyAction(GLUT_KEY_F3, nothing, "f3"));
  EXPECT_FALSE(g3x_SetSpecialKeyAction(GLUT_KEY_F3, nothing, "twice"));
  double a = 1.0;
  int n = 10;
  EXPECT_TRUE(g3x_SetControlParameter_d(&a, "a", 0.25, 0.0, 2.0, '+'));
  EXPECT_TRUE(g3x_SetControlParameter_i(&n, "n", 2, 1, 100, '*'));
  EXPECT_FALSE(g3x_SetControlParameter_d(nullptr, "null", 1, 0, 1, '+'));
  EXPECT_FALSE(g3x_SetControlParameter_d(&a, "bad mode", 1, 0, 1, '/'));
  g3x_ChangeControlParameter(GLUT_KEY_UP);
  EXPECT_DOUBLE_EQ(a, 1.25);
  g3x_ChangeControlParameter(GLUT_KEY_RIGHT);
  EXPECT_DOUBLE_EQ(a, 2.0);
  g3x_ChangeControlParameter(GLUT_KEY_UP);  // kept in [min, max]
  EXPECT_DOUBLE_EQ(a, 2.0);
  g3x_ChangeControlParameter(GLUT_KEY_PAGE_UP);  // select n
  g3x_ChangeControlParameter(GLUT_KEY_UP);
  EXPECT_EQ(n, 20);
  g3x_ChangeControlParameter(GLUT_KEY_DOWN);
  g3x_ChangeControlParameter(GLUT_KEY_DOWN);
  EXPECT_EQ(n, 5);
  g3x_ChangeControlParameter(GLUT_KEY_LEFT);
  EXPECT_EQ(n, 1);
  double v = 0.5;
  EXPECT_GE(g3x_CreateScrollv_d("v", &v, 0.0, 1.0, 1.0, "a value"), 0);
  EXPECT_EQ(g3x_CreateScrollv_d("bad", &v, 1.0, 0.0, 1.0, "min > max"), -1);
}
