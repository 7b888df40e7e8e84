// The shared formulas (include/illum/shading/illumination.glsl) against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "illum/model.h"
#include "illum/shading/shading.h"

using namespace illum;
using namespace illum::glsl;

namespace {
const glm::vec3 kN(0.0f, 0.0f, 1.0f);
const glm::vec3 kWhite(1.0f);
const glm::vec3 kRed(1.0f, 0.0f, 0.0f);

void expectVec(glm::vec3 a, glm::vec3 b, float eps = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}
}  // namespace

TEST(Shading, CourseExponentsOfTheSource) {
  EXPECT_NEAR(illum_course_exponent(0.2f), 1.25f, 1e-6f);
  EXPECT_NEAR(illum_course_exponent(0.5f), 2.0f, 1e-6f);
  EXPECT_NEAR(illum_course_exponent(0.8f), 5.0f, 1e-5f);
  EXPECT_NEAR(illum_course_exponent(0.99f), 100.0f, 1e-3f);
}

TEST(Shading, MirrorDirection) {
  // w at 45° in the xz plane reflects to the other side: w_r = 2(N·w)N - w.
  const glm::vec3 w = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
  expectVec(illum_mirror(kN, w), glm::normalize(glm::vec3(-1.0f, 0.0f, 1.0f)));
  expectVec(illum_mirror(kN, kN), kN);
}

TEST(Shading, DiffuseLightAlongNormalGivesDiffTimesColour) {
  expectVec(illum_diffuse(kN, kN, glm::vec3(0.2f, 0.4f, 0.6f), 0.5f, kWhite),
            glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(Shading, DiffuseFollowsCosine) {
  const float a = glm::radians(60.0f);
  const glm::vec3 w(std::sin(a), 0.0f, std::cos(a));
  expectVec(illum_diffuse(kN, w, kWhite, 0.8f, kWhite), glm::vec3(0.8f * 0.5f));
}

TEST(Shading, LightBelowTheHorizonGivesNothing) {
  const glm::vec3 below = glm::normalize(glm::vec3(1.0f, 0.0f, -0.1f));
  for (int model = 0; model < 4; ++model) {
    expectVec(illum_diffuse(kN, below, kWhite, 1.0f, kWhite), glm::vec3(0.0f));
    // Even seen exactly along the mirror direction, no highlight below the horizon.
    expectVec(illum_specular(model, kN, below, illum_mirror(kN, below), kWhite, 1.0f, 0.5f, kWhite),
              glm::vec3(0.0f));
  }
}

TEST(Shading, CourseHighlightAlongMirrorIsSpecTimesShine) {
  const glm::vec3 w = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
  const glm::vec3 v = illum_mirror(kN, w);
  for (float shine : {0.2f, 0.5f, 0.8f, 0.99f}) {
    // Full highlight spec·shine·1^e·Col^L, in the light's colour, not the object's.
    expectVec(illum_specular(ILLUM_MODEL_COURSE, kN, w, v, kRed, 0.5f, shine, kWhite),
              glm::vec3(0.5f * shine), 1e-5f);
  }
}

TEST(Shading, CourseHighlightFalloffForTheFourExponents) {
  // Viewer 30° away from w_r: (cos 30°)^(1/(1-shine)).
  const glm::vec3 w = kN;  // light along N, so w_r = N
  const float a = glm::radians(30.0f);
  const glm::vec3 v(std::sin(a), 0.0f, std::cos(a));
  const float c = std::cos(a);
  const float expected[4][2] = {{0.2f, std::pow(c, 1.25f)}, {0.5f, c * c},
                                {0.8f, std::pow(c, 5.0f)}, {0.99f, std::pow(c, 100.0f)}};
  for (const auto& e : expected) {
    const glm::vec3 s = illum_specular(ILLUM_MODEL_COURSE, kN, w, v, kWhite, 1.0f, e[0], kWhite);
    EXPECT_NEAR(s.x, e[0] * e[1], 1e-5f) << "shine " << e[0];
  }
  EXPECT_NEAR(std::pow(c, 100.0f), 5.6e-7f, 1e-7f);  // 0.99 is a very sharp highlight
}

TEST(Shading, ViewerBehindTheMirrorDirectionGetsNoHighlight) {
  const glm::vec3 w = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
  const glm::vec3 v = glm::normalize(glm::vec3(1.0f, 0.0f, 0.05f));  // -u·w_r < 0
  ASSERT_LT(glm::dot(v, illum_mirror(kN, w)), 0.0f);
  expectVec(illum_specular(ILLUM_MODEL_COURSE, kN, w, v, kWhite, 1.0f, 0.5f, kWhite), glm::vec3(0.0f));
}

TEST(Shading, ShineLimitsAreFinite) {
  // shine = 0: factor spec·shine = 0, exponent 1: no highlight.
  const glm::vec3 v = kN;
  expectVec(illum_specular(ILLUM_MODEL_COURSE, kN, kN, v, kWhite, 1.0f, 0.0f, kWhite), glm::vec3(0.0f));
  // shine = 1: limit of x^(1/(1-s)): 1 exactly along w_r, 0 elsewhere. Never NaN or inf.
  EXPECT_EQ(illum_course_highlight(1.0f, 1.0f), 1.0f);
  EXPECT_EQ(illum_course_highlight(0.999999f, 1.0f), 0.0f);
  EXPECT_EQ(illum_course_highlight(0.0f, 1.0f), 0.0f);
  for (float c : {-1.0f, 0.0f, 0.3f, 0.999f, 1.0f})
    for (float s : {0.0f, 0.5f, 0.999f, 1.0f}) EXPECT_TRUE(std::isfinite(illum_course_highlight(c, s)));
  const glm::vec3 sp = illum_specular(ILLUM_MODEL_COURSE, kN, kN, v, kWhite, 1.0f, 1.0f, kWhite);
  EXPECT_TRUE(std::isfinite(sp.x));
  EXPECT_NEAR(sp.x, 1.0f, 1e-6f);
  // Near the limit the course formula tends to it continuously.
  EXPECT_NEAR(illum_course_highlight(0.9f, 0.9999f), 0.0f, 1e-6f);
}

TEST(Shading, OpenGlVariantUsesGlobalAmbientAndShininess128) {
  // C = 0.2·ambi·col + La·ambi·col + diff·col·(N·L) + spec·col·(N·H)^(128 shine) (model.md §3)
  const glm::vec3 col(0.5f, 1.0f, 0.25f);
  expectVec(illum_ambient(ILLUM_MODEL_OPENGL, col, 0.1f, glm::vec3(7.0f)), 0.2f * 0.1f * col);
  expectVec(illum_light_ambient(ILLUM_MODEL_OPENGL, col, 0.1f, kWhite), 0.1f * col);
  EXPECT_FLOAT_EQ(illum_gl_shininess(0.5f), 64.0f);
  // Light and infinite viewer both along N: H = N, (N·H)^64 = 1, tinted by the object colour.
  expectVec(illum_specular(ILLUM_MODEL_OPENGL, kN, kN, kN, col, 0.5f, 0.5f, kWhite), 0.5f * col);
  // H at 10° from N: cos(10°)^64.
  const float a = glm::radians(20.0f);
  const glm::vec3 w(std::sin(a), 0.0f, std::cos(a));
  const float nh = std::cos(glm::radians(10.0f));
  const glm::vec3 s = illum_specular(ILLUM_MODEL_OPENGL, kN, w, kN, kWhite, 1.0f, 0.5f, kWhite);
  EXPECT_NEAR(s.x, std::pow(nh, 64.0f), 1e-5f);
  // shininess 0: (N·H)^0 = 1 wherever N·L > 0.
  EXPECT_NEAR(illum_specular(ILLUM_MODEL_OPENGL, kN, w, kN, kWhite, 1.0f, 0.0f, kWhite).x, 1.0f, 1e-6f);
}

TEST(Shading, PhongAndBlinnPhong) {
  const float a = glm::radians(20.0f);
  const glm::vec3 w(std::sin(a), 0.0f, std::cos(a));
  const glm::vec3 v = kN;
  // Phong: (v·w_r)^(128 shine); w_r is 20° on the other side of N = v, so v·w_r = cos 20°.
  EXPECT_NEAR(illum_specular(ILLUM_MODEL_PHONG, kN, w, v, kRed, 1.0f, 0.1f, kWhite).y,
              std::pow(std::cos(glm::radians(20.0f)), 12.8f), 1e-5f);
  // Blinn-Phong: (N·H)^(128 shine) with N·H = cos 10°, untinted.
  EXPECT_NEAR(illum_specular(ILLUM_MODEL_BLINN_PHONG, kN, w, v, kRed, 1.0f, 0.1f, kWhite).y,
              std::pow(std::cos(glm::radians(10.0f)), 12.8f), 1e-5f);
  // Ambient once, times the scene's ambient light.
  expectVec(illum_ambient(ILLUM_MODEL_PHONG, kRed, 0.1f, glm::vec3(0.5f)), glm::vec3(0.05f, 0, 0));
}

TEST(Shading, ComponentMasks) {
  const glm::vec3 w = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
  const glm::vec3 v = illum_mirror(kN, w);
  const glm::vec3 col(0.4f, 0.6f, 0.8f);
  const float nw = glm::dot(kN, w);
  const glm::vec3 d = 0.5f * nw * col, s = glm::vec3(0.5f * 0.5f);
  auto c = [&](int mask) {
    return illum_light_contribution(ILLUM_MODEL_COURSE, mask, kN, w, v, col, 0.1f, 0.5f, 0.5f,
                                    0.5f, kWhite, kWhite, kWhite);
  };
  expectVec(c(ILLUM_DIFFUSE), d, 1e-5f);
  expectVec(c(ILLUM_SPECULAR), s, 1e-5f);
  expectVec(c(ILLUM_DIFFUSE | ILLUM_SPECULAR), d + s, 1e-5f);
  expectVec(c(ILLUM_AMBIENT), glm::vec3(0.0f));  // course: a light's ambient is not used
}

TEST(ShadePoint, SeveralLightsSumDiffuseAndSpecularAmbientOnce) {
  const Material m(glm::vec3(1.0f, 0.5f, 0.25f), 0.1f, 0.5f, 0.5f, 0.5f, 0.0f);
  const glm::vec3 P(0.0f), N = kN, eye(0.0f, 0.0f, 10.0f);
  PointLight l1, l2;
  l1.position = glm::vec3(0.0f, 0.0f, 3.0f);           // along N: N·w = 1, w_r = v
  l2.position = glm::vec3(3.0f, 0.0f, 3.0f);           // 45°: N·w = √½
  l2.diffuse = glm::vec3(0.5f);
  l2.specular = glm::vec3(0.0f);
  ShadingContext ctx;
  const glm::vec3 c = shadePoint(ctx, m, P, N, eye, {l1, l2});
  const float k2 = std::sqrt(0.5f);
  const glm::vec3 expected = 0.1f * m.color                // ambient once
                             + 0.5f * 1.0f * m.color + 0.5f * 0.5f * glm::vec3(1.0f)  // light 1
                             + 0.5f * k2 * m.color * 0.5f;  // light 2: diffuse only
  expectVec(c, expected, 1e-5f);
  // Light 1 in shadow: its diffuse and specular go, ambient stays.
  const bool vis[2] = {false, true};
  expectVec(shadePoint(ctx, m, P, N, eye, {l1, l2}, vis), 0.1f * m.color + 0.5f * k2 * m.color * 0.5f,
            1e-5f);
}

TEST(ShadePoint, OpenGlAmbientIs1Point2TimesAmbiColourWithOneWhiteLight) {
  const Material m(glm::vec3(0.5f, 0.5f, 1.0f), 0.25f, 0.0f, 0.0f, 0.5f, 0.0f);
  ShadingContext ctx;
  ctx.model = Model::OpenGL;
  const glm::vec3 c = shadePoint(ctx, m, glm::vec3(0.0f), kN, glm::vec3(0, 0, 5), {PointLight{}});
  expectVec(c, 1.2f * 0.25f * m.color, 1e-6f);
}

TEST(Model, NamesAndMasks) {
  EXPECT_EQ(parseModel("blinn-phong"), Model::BlinnPhong);
  EXPECT_STREQ(modelName(Model::OpenGL), "opengl");
  EXPECT_THROW(parseModel("gouraud"), std::exception);
  EXPECT_EQ(parseComponents("ambient,specular"), Ambient | Specular);
  EXPECT_EQ(parseComponents("all"), AllComponents);
  EXPECT_THROW(parseComponents("ambient,shiny"), std::exception);
}
