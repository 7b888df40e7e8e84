// illum's images against a small independent implementation of model.md §2, §3 and §7 written
// here in double precision (its own camera, intersection and formulas; nothing shared with
// the library but the scene file): at least 99.5 % of pixels within 2/255 (issue 2).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "illum/cpu/render.h"
#include "illum/scene_file.h"

namespace {

using V = glm::dvec3;

struct RefSphere {
  V c;
  double r;
  V col;
  double ambi, diff, spec, shine;
  double kr = 0.0;  // mirror weight (Whitted)
};
struct RefLight {
  V pos, La, Ld, Ls;
};
struct RefScene {
  V eye, target;
  double fovy, near, far;
  std::vector<RefLight> lights;
  std::vector<RefSphere> spheres;
  V background;
  bool opengl;
  bool shadows = false;
  int depth = 5;
};

// Nearest sphere hit along o + t·d with t > tmin (and depth bounds when `clip`).
const RefSphere* nearest(const RefScene& s, V o, V d, double tmin, double& best,
                         bool clip = false) {
  const V fwd = glm::normalize(s.target - s.eye);
  best = 1e300;
  const RefSphere* hit = nullptr;
  for (const RefSphere& q : s.spheres) {
    const V oc = o - q.c;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - q.r * q.r;
    const double disc = b * b - c;
    if (disc < 0) continue;
    for (double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)}) {
      if (t <= tmin || t >= best) continue;
      if (clip) {
        const double depth = t * glm::dot(d, fwd);
        if (depth < s.near || depth > s.far) continue;
      }
      best = t;
      hit = &q;
      break;
    }
  }
  return hit;
}

// model.md §2 / §3 at one point, in double precision; with shadows, a light hidden by a sphere
// adds nothing but its ambient; Whitted's mirror term on top.
V shade(const RefScene& s, const RefSphere& o, V P, V N, V d, int depth = 0) {
  if (glm::dot(N, d) > 0) N = -N;
  const V toEye = -d;
  const V fwd = glm::normalize(s.target - s.eye);
  V c = s.opengl ? 0.2 * o.ambi * o.col : o.ambi * o.col;
  for (const RefLight& L : s.lights) {
    const V w = glm::normalize(L.pos - P);
    const double nw = glm::dot(N, w);
    if (s.opengl) c += L.La * o.ambi * o.col;
    if (nw <= 0) continue;
    if (s.shadows) {
      double t = 0;
      if (nearest(s, P, w, 1e-9, t) && t < glm::length(L.pos - P)) continue;
    }
    c += o.diff * nw * o.col * L.Ld;
    if (s.opengl) {
      const V H = glm::normalize(w - fwd);  // infinite viewer: V = -forward
      const double nh = std::max(0.0, glm::dot(N, H));
      c += std::pow(nh, 128.0 * o.shine) * o.spec * o.col * L.Ls;
    } else {
      const V wr = 2.0 * nw * N - w;
      const double rv = glm::dot(toEye, wr);
      if (rv > 0) c += o.spec * o.shine * std::pow(rv, 1.0 / (1.0 - o.shine)) * L.Ls;
    }
  }
  if (o.kr > 0 && depth < s.depth) {
    const V r = d - 2.0 * glm::dot(d, N) * N;
    double t = 0;
    const RefSphere* q = nearest(s, P, r, 1e-9, t);
    V seen = s.background;
    if (q) {
      const V Q = P + t * r;
      seen = shade(s, *q, Q, glm::normalize(Q - q->c), r, depth + 1);
    }
    c += o.kr * seen;
  }
  return c;
}

std::vector<std::uint8_t> reference(const RefScene& s, int W, int H) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(W) * H * 3);
  const V f = glm::normalize(s.target - s.eye);
  const V r = glm::normalize(glm::cross(f, V(0, 0, 1)));
  const V u = glm::cross(r, f);
  const double th = std::tan(s.fovy * M_PI / 360.0), aspect = double(W) / H;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const double x = (2.0 * (i + 0.5) / W - 1.0) * th * aspect;
      const double y = (1.0 - 2.0 * (j + 0.5) / H) * th;
      const V d = glm::normalize(f + x * r + y * u);
      double best = 1e300;
      const RefSphere* hit = nearest(s, s.eye, d, 0.0, best, true);
      V c = s.background;
      if (hit) {
        const V P = s.eye + best * d;
        c = shade(s, *hit, P, glm::normalize(P - hit->c), d);
      }
      for (int k = 0; k < 3; ++k)
        out[(static_cast<std::size_t>(j) * W + i) * 3 + k] =
            static_cast<std::uint8_t>(std::floor(std::min(1.0, std::max(0.0, c[k])) * 255.0 + 0.5));
    }
  return out;
}

std::string vec(V v) {
  return "[" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + "]";
}

std::string toJson(const RefScene& s) {
  std::string j = "{\"camera\": {\"position\": " + vec(s.eye) + ", \"target\": " + vec(s.target) +
                  ", \"fovy\": " + std::to_string(s.fovy) +
                  ", \"near\": " + std::to_string(s.near) + ", \"far\": " + std::to_string(s.far) +
                  "},\n\"model\": \"" + (s.opengl ? "opengl" : "course") +
                  "\", \"background\": " + vec(s.background) +
                  ", \"raytrace\": {\"shadows\": " + (s.shadows ? "true" : "false") +
                  ", \"depth\": " + std::to_string(s.depth) + "}" + ",\n\"lights\": [";
  for (std::size_t i = 0; i < s.lights.size(); ++i)
    j += std::string(i ? "," : "") + "{\"position\": " + vec(s.lights[i].pos) +
         ", \"ambient\": " + vec(s.lights[i].La) + ", \"diffuse\": " + vec(s.lights[i].Ld) +
         ", \"specular\": " + vec(s.lights[i].Ls) + "}";
  j += "],\n\"objects\": [";
  for (std::size_t i = 0; i < s.spheres.size(); ++i) {
    const RefSphere& o = s.spheres[i];
    j += std::string(i ? ",\n" : "") + "{\"shape\": \"sphere\", \"center\": " + vec(o.c) +
         ", \"radius\": " + std::to_string(o.r) + ", \"material\": {\"color\": " + vec(o.col) +
         ", \"ambi\": " + std::to_string(o.ambi) + ", \"diff\": " + std::to_string(o.diff) +
         ", \"spec\": " + std::to_string(o.spec) + ", \"shine\": " + std::to_string(o.shine) +
         ", \"reflection\": " + std::to_string(o.kr) + ", \"alpha\": 0}}";
  }
  return j + "]}";
}

void expectAgreement(const RefScene& s, int W, int H) {
  const illum::Scene scene = illum::parseScene(toJson(s), "reference-scene");
  illum::RenderOptions o;
  o.width = W;
  o.height = H;
  const illum::Image8 img = illum::to8bit(illum::render(scene, o));
  const std::vector<std::uint8_t> ref = reference(s, W, H);
  int within = 0, worst = 0;
  for (int p = 0; p < W * H; ++p) {
    int d = 0;
    for (int k = 0; k < 3; ++k)
      d = std::max(d, std::abs(int(img.rgb[p * 3 + k]) - int(ref[p * 3 + k])));
    within += d <= 2;
    worst = std::max(worst, d);
  }
  const double frac = double(within) / (W * H);
  EXPECT_GE(frac, 0.995) << "worst difference " << worst;
  // Away from silhouettes the two agree to the rounding: the bulk of pixels is exact.
  ::testing::Test::RecordProperty("fraction_within_2", std::to_string(frac));
}

}  // namespace

TEST(Reference, SpecExampleScene) {
  RefScene s{V(5),
             V(0),
             40,
             1,
             100,
             {{V(5), V(1), V(1), V(1)}},
             {{V(0), 1, V(1, 0, 0), 0.1, 0.5, 0.5, 0.8}},
             V(0),
             false};
  expectAgreement(s, 320, 240);
}

TEST(Reference, ShineFigureSpheresAndTwoColouredLights) {
  RefScene s{
      V(6, -3, 4),
      V(0, 0, 0.3),
      35,
      1,
      100,
      {{V(5, 5, 5), V(1), V(1), V(1)}, {V(-4, -2, 3), V(0.2), V(0.3, 0.4, 1.0), V(1, 0.9, 0.5)}},
      {},
      V(0.1, 0.1, 0.15),
      false};
  const double shines[4] = {0.2, 0.5, 0.8, 0.99};
  for (int k = 0; k < 4; ++k)
    s.spheres.push_back({V(-3.0 + 2.0 * k, 1.0 - k, 0.0), 0.9, V(0.85, 0.25 + 0.2 * k, 0.15), 0.1,
                         0.5, 0.5, shines[k]});
  s.spheres.push_back({V(0, 0, -101), 100, V(0.6), 0.2, 0.7, 0.1, 0.3});  // a huge floor sphere
  expectAgreement(s, 400, 300);
}

TEST(Reference, OpenGlModel) {
  RefScene s{V(4, 6, 3),
             V(0.5, 0, 0),
             40,
             1,
             100,
             {{V(5, 5, 7.07), V(1), V(1), V(1)}},
             {{V(0), 1, V(0.2, 0.6, 0.9), 0.2, 0.6, 0.7, 0.3},
              {V(2, -1, 0.5), 0.7, V(1, 0.8, 0.1), 0.1, 0.8, 0.4, 0.9}},
             V(0),
             true};
  expectAgreement(s, 320, 240);
}

TEST(Reference, CameraInsideTheNearPlaneAndFarClip) {
  RefScene s{V(0, -3, 0.5),
             V(0, 0, 0),
             60,
             2.2,
             5,
             {{V(0, -3, 3), V(1), V(1), V(1)}},
             {{V(0), 1, V(0.9, 0.9, 0.2), 0.1, 0.6, 0.5, 0.5},
              {V(0, 4, 0), 1.5, V(0.3, 0.9, 0.3), 0.1, 0.6, 0.5, 0.5}},
             V(0, 0, 0.3),
             false};
  expectAgreement(s, 240, 180);
}

TEST(Reference, ShadowsAndMirrorReflectionsDepth5) {
  // Spheres on a huge "ground" sphere, a mirror ball, two lights: hard shadows and mirror
  // reflections to depth 5 (model.md §8's keys), against the double-precision Whitted above.
  RefScene s{V(7, 5, 3.5),
             V(0, 0, 0.6),
             40,
             1,
             100,
             {{V(4, 6, 8), V(1), V(1), V(1)}, {V(-5, 2, 6), V(0.3), V(0.4, 0.4, 0.5), V(0.5)}},
             {},
             V(0.2, 0.3, 0.5),
             false,
             true,
             5};
  s.spheres.push_back({V(0, 0, -1000), 1000, V(0.8, 0.8, 0.75), 0.15, 0.7, 0.0, 0.2, 0.2});
  s.spheres.push_back({V(0, 0, 1), 1, V(0.9), 0.0, 0.1, 0.6, 0.95, 0.8});
  s.spheres.push_back({V(1.2, 2.2, 0.6), 0.6, V(0.9, 0.15, 0.1), 0.1, 0.7, 0.5, 0.8, 0.0});
  s.spheres.push_back({V(-1.5, 1.8, 0.5), 0.5, V(0.1, 0.3, 0.9), 0.1, 0.7, 0.5, 0.8, 0.3});
  s.spheres.push_back({V(2.4, -0.6, 0.7), 0.7, V(0.2, 0.9, 0.3), 0.1, 0.6, 0.4, 0.7, 0.5});
  expectAgreement(s, 400, 300);
}

TEST(Reference, ShadowsWithTheOpenGlModelAndDepth1) {
  RefScene s{V(5, -4, 4), V(0, 0, 0.5), 45,   1,    100, {{V(2, -3, 7), V(1), V(1), V(1)}},
             {},          V(0.05),      true, true, 1};
  s.spheres.push_back({V(0, 0, -500), 500, V(0.7, 0.7, 0.6), 0.2, 0.7, 0.2, 0.3, 0.5});
  s.spheres.push_back({V(0, 0, 1), 1, V(0.9, 0.5, 0.2), 0.1, 0.6, 0.5, 0.6, 0.4});
  expectAgreement(s, 320, 240);
}
