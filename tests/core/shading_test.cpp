// The shared formulas (include/illum/shading/illumination.glsl) against hand-computed values.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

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
  const float expected[4][2] = {{0.2f, std::pow(c, 1.25f)},
                                {0.5f, c * c},
                                {0.8f, std::pow(c, 5.0f)},
                                {0.99f, std::pow(c, 100.0f)}};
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
  expectVec(illum_specular(ILLUM_MODEL_COURSE, kN, w, v, kWhite, 1.0f, 0.5f, kWhite),
            glm::vec3(0.0f));
}

TEST(Shading, ShineLimitsAreFinite) {
  // shine = 0: factor spec·shine = 0, exponent 1: no highlight.
  const glm::vec3 v = kN;
  expectVec(illum_specular(ILLUM_MODEL_COURSE, kN, kN, v, kWhite, 1.0f, 0.0f, kWhite),
            glm::vec3(0.0f));
  // shine = 1: limit of x^(1/(1-s)): 1 exactly along w_r, 0 elsewhere. Never NaN or inf.
  EXPECT_EQ(illum_course_highlight(1.0f, 1.0f), 1.0f);
  EXPECT_EQ(illum_course_highlight(0.999999f, 1.0f), 0.0f);
  EXPECT_EQ(illum_course_highlight(0.0f, 1.0f), 0.0f);
  for (float c : {-1.0f, 0.0f, 0.3f, 0.999f, 1.0f})
    for (float s : {0.0f, 0.5f, 0.999f, 1.0f})
      EXPECT_TRUE(std::isfinite(illum_course_highlight(c, s)));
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
  EXPECT_NEAR(illum_specular(ILLUM_MODEL_OPENGL, kN, w, kN, kWhite, 1.0f, 0.0f, kWhite).x, 1.0f,
              1e-6f);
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
    return illum_light_contribution(ILLUM_MODEL_COURSE, mask, kN, w, v, col, 0.1f, 0.5f, 0.5f, 0.5f,
                                    kWhite, kWhite, kWhite);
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
  l1.position = glm::vec3(0.0f, 0.0f, 3.0f);  // along N: N·w = 1, w_r = v
  l2.position = glm::vec3(3.0f, 0.0f, 3.0f);  // 45°: N·w = √½
  l2.diffuse = glm::vec3(0.5f);
  l2.specular = glm::vec3(0.0f);
  ShadingContext ctx;
  const glm::vec3 c = shadePoint(ctx, m, P, N, eye, {l1, l2});
  const float k2 = std::sqrt(0.5f);
  const glm::vec3 expected = 0.1f * m.color  // ambient once
                             + 0.5f * 1.0f * m.color + 0.5f * 0.5f * glm::vec3(1.0f)  // light 1
                             + 0.5f * k2 * m.color * 0.5f;  // light 2: diffuse only
  expectVec(c, expected, 1e-5f);
  // Light 1 in shadow: its diffuse and specular go, ambient stays.
  const bool vis[2] = {false, true};
  expectVec(shadePoint(ctx, m, P, N, eye, {l1, l2}, vis),
            0.1f * m.color + 0.5f * k2 * m.color * 0.5f, 1e-5f);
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

// lightTerms: one light at one point, against the hand-computed formulas of docs/model.md
// §2 (course) and §3 (opengl), with the N·w ≤ 0 guard and the component mask.
TEST(LightTerms, CourseVectorsAndTermsByHand) {
  const Material m(glm::vec3(1.0f, 0.5f, 0.25f), 0.1f, 0.6f, 0.5f, 0.5f, 0.0f);
  const glm::vec3 P(0.0f), eye(0.0f, 0.0f, 10.0f);
  PointLight L;
  L.position = glm::vec3(4.0f, 0.0f, 3.0f);  // w = (0.8, 0, 0.6): N·w = 0.6
  L.diffuse = glm::vec3(0.5f);
  const LightTerms t = lightTerms(ShadingContext{}, m, P, kN, eye, L);
  ASSERT_TRUE(t.lit);
  expectVec(t.N, kN);
  expectVec(t.w, glm::vec3(0.8f, 0.0f, 0.6f));
  expectVec(t.wr, glm::vec3(-0.8f, 0.0f, 0.6f));  // 2 (N·w) N − w
  expectVec(t.toEye, kN);
  expectVec(t.v, kN);                                  // course: the local viewer, v = −u
  expectVec(t.ambient, glm::vec3(0.0f));               // §2: the course model never uses La
  expectVec(t.diffuse, 0.6f * 0.6f * m.color * 0.5f);  // diff (N·w) Col Ld
  // spec shine (v·w_r)^(1/(1−shine)) Ls = 0.5 · 0.5 · 0.6² (untinted).
  expectVec(t.specular, glm::vec3(0.5f * 0.5f * 0.36f), 1e-6f);
}

TEST(LightTerms, OpenGlUsesTheInfiniteViewerAndTheLightsAmbient) {
  const Material m(glm::vec3(0.5f, 1.0f, 0.25f), 0.2f, 0.6f, 0.5f, 0.5f, 0.0f);
  ShadingContext ctx;
  ctx.model = Model::OpenGL;
  ctx.infiniteViewer = kN;
  PointLight L;
  L.position = glm::vec3(0.0f, 0.0f, 2.0f);  // w = N = V: N·H = 1
  L.ambient = glm::vec3(0.5f);
  // The eye off to one side: v is still the infinite viewer, −u is not.
  const LightTerms t = lightTerms(ctx, m, glm::vec3(0.0f), kN, glm::vec3(3.0f, 0.0f, 4.0f), L);
  expectVec(t.toEye, glm::vec3(0.6f, 0.0f, 0.8f));
  expectVec(t.v, kN);
  expectVec(t.ambient, 0.5f * 0.2f * m.color);  // La ambi col
  expectVec(t.diffuse, 0.6f * 1.0f * m.color);  // diff (N·w) col Ld
  expectVec(t.specular, 0.5f * m.color);        // spec col (N·H)^(128 shine) Ls, tinted
}

TEST(LightTerms, LightBelowTheHorizonGivesNoDiffuseNorSpecular) {
  const Material m(glm::vec3(1.0f), 0.3f, 1.0f, 1.0f, 0.0f, 0.0f);  // shine 0: 0^0 = 1 (§3)
  PointLight L;
  L.position = glm::vec3(1.0f, 0.0f, -1.0f);  // N·w < 0
  for (Model model : {Model::Course, Model::OpenGL, Model::Phong, Model::BlinnPhong}) {
    ShadingContext ctx;
    ctx.model = model;
    const LightTerms t = lightTerms(ctx, m, glm::vec3(0.0f), kN, glm::vec3(0, 0, 5), L);
    SCOPED_TRACE(modelName(model));
    ASSERT_TRUE(t.lit);
    expectVec(t.diffuse, glm::vec3(0.0f));
    expectVec(t.specular, glm::vec3(0.0f));
    // The opengl model's La term stays below the horizon (§3).
    expectVec(t.ambient, model == Model::OpenGL ? glm::vec3(0.3f) : glm::vec3(0.0f));
  }
  // Exactly on the horizon (N·w = 0): nothing either.
  L.position = glm::vec3(1.0f, 0.0f, 0.0f);
  const LightTerms t = lightTerms(ShadingContext{}, m, glm::vec3(0.0f), kN, glm::vec3(0, 0, 5), L);
  expectVec(t.diffuse + t.specular, glm::vec3(0.0f));
}

TEST(LightTerms, TheMaskKeepsOnlyTheNamedTerms) {
  const Material m(glm::vec3(0.4f, 0.6f, 0.8f), 0.2f, 0.5f, 0.5f, 0.5f, 0.0f);
  PointLight L;
  L.position = glm::vec3(0.0f, 0.0f, 2.0f);
  ShadingContext ctx;
  ctx.model = Model::OpenGL;
  ctx.infiniteViewer = kN;
  const LightTerms all = lightTerms(ctx, m, glm::vec3(0.0f), kN, glm::vec3(0, 0, 5), L);
  for (int mask = 1; mask <= AllComponents; ++mask) {
    ctx.components = mask;
    const LightTerms t = lightTerms(ctx, m, glm::vec3(0.0f), kN, glm::vec3(0, 0, 5), L);
    SCOPED_TRACE(mask);
    expectVec(t.ambient, (mask & Ambient) ? all.ambient : glm::vec3(0.0f));
    expectVec(t.diffuse, (mask & Diffuse) ? all.diffuse : glm::vec3(0.0f));
    expectVec(t.specular, (mask & Specular) ? all.specular : glm::vec3(0.0f));
  }
  EXPECT_GT(all.ambient.x * all.diffuse.x * all.specular.x, 0.0f);
}

TEST(LightTerms, ALightExactlyAtThePointLightsNothing) {
  PointLight L;
  L.position = glm::vec3(1.0f, 2.0f, 3.0f);
  ShadingContext ctx;
  ctx.model = Model::OpenGL;  // even its ambient term goes, as in shadePoint
  const LightTerms t = lightTerms(ctx, Material{}, L.position, kN, glm::vec3(0, 0, 9), L);
  EXPECT_FALSE(t.lit);
  expectVec(t.ambient + t.diffuse + t.specular, glm::vec3(0.0f));
}

// The viewer's probe (pointTerms) shows what shadePoint draws, for every model and mask.
TEST(PointTerms, SumToShadePointsColour) {
  const Material m(glm::vec3(0.9f, 0.5f, 0.2f), 0.15f, 0.6f, 0.7f, 0.3f, 0.0f);
  std::vector<PointLight> lights(3);
  lights[0].position = glm::vec3(2.0f, 1.0f, 3.0f);
  lights[1].position = glm::vec3(-1.0f, 0.5f, -2.0f);  // below the horizon at most points
  lights[1].ambient = glm::vec3(0.3f);
  lights[2].position = glm::vec3(0.5f, -3.0f, 1.0f);
  lights[2].specular = glm::vec3(0.5f, 0.25f, 1.0f);
  const glm::vec3 eye(4.0f, 3.0f, 5.0f);
  const glm::vec3 points[][2] = {{{0, 0, 1}, {0, 0, 1}},
                                 {{0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}},
                                 {{0, -0.8f, 0.6f}, {0, -0.8f, 0.6f}},
                                 {{1, 0, 0}, {1, 0, 0}}};
  for (Model model : {Model::Course, Model::OpenGL, Model::Phong, Model::BlinnPhong})
    for (int mask : {int(AllComponents), int(Ambient), Diffuse | Specular, int(Specular)})
      for (const auto& pn : points) {
        ShadingContext ctx;
        ctx.model = model;
        ctx.components = mask;
        ctx.sceneAmbient = glm::vec3(0.5f, 1.0f, 0.75f);
        ctx.infiniteViewer = glm::normalize(eye);
        const PointTerms p = pointTerms(ctx, m, pn[0], pn[1], eye, lights);
        SCOPED_TRACE(std::string(modelName(model)) + " mask " + std::to_string(mask));
        expectVec(p.ambient + p.diffuse + p.specular, shadePoint(ctx, m, pn[0], pn[1], eye, lights),
                  1e-6f);
      }
}
