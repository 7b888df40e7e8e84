// Fuzz harness: the libg3x calls that take a program's values and need no OpenGL context:
// colours (HSV conversions, colour maps), the trigonometric tables, the scrollbars, switches,
// control parameters and the arrow keys applied to them, the camera and light setters, the
// background, the vector, matrix and quaternion helpers. The bytes are a sequence of calls,
// each with arguments from boundary sets (±0, denormals, 1e-308, 1, 1e18, 1e19, 1e300, ±inf,
// NaN, INT_MIN, ...): what a student's program may pass, computed or typed. A crash or a
// sanitizer report (undefined behaviour included: a float converted to an out-of-range int)
// is a finding.
//
// libg3x.so keeps its controls for the life of the process and has no call to remove them;
// so that a long run does not grow without end, the harness stops creating controls after
// kMaxControls of them in a process (the checks of invalid arguments still run).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "g3x/g3x.h"
#include "scene_generator.h"  // Choices

namespace {

constexpr int kMaxControls = 2048;
int gControls = 0;

// The program's variables the controls are bound to (the library keeps their addresses).
double gDoubles[8];
int gInts[8];
bool gFlags[4];
G3Xpoint gTracked[4];

double number(illum_fuzz::Choices& c) {
  static const double kValues[] = {0.0,
                                   -0.0,
                                   5e-324,
                                   1e-308,
                                   1.4e-45,
                                   1e-38,
                                   1e-12,
                                   1e-6,
                                   0.5,
                                   1.0,
                                   -1.0,
                                   2.0,
                                   1.0000001,
                                   0.9999999,
                                   3.14159265358979,
                                   6.28318530717959,
                                   -6.28318530717959,
                                   100.0,
                                   720.0,
                                   1e6,
                                   2147483647.0,
                                   2147483648.0,
                                   -2147483649.0,
                                   9.3e18,
                                   1e19,
                                   -1e19,
                                   1e20,
                                   3e38,
                                   3.5e38,
                                   1e300,
                                   -1e300,
                                   std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN()};
  constexpr unsigned kCount = sizeof kValues / sizeof kValues[0];
  const unsigned k = c.pick(kCount + 6);
  if (k < kCount) return kValues[k];
  return static_cast<int>(c.range(-1000, 1000)) / 64.0;
}

int integer(illum_fuzz::Choices& c) {
  static const int kValues[] = {0,
                                1,
                                -1,
                                2,
                                3,
                                12,
                                13,
                                16,
                                720,
                                -720,
                                100000,
                                std::numeric_limits<int>::max(),
                                std::numeric_limits<int>::min()};
  constexpr unsigned kCount = sizeof kValues / sizeof kValues[0];
  const unsigned k = c.pick(kCount + 4);
  if (k < kCount) return kValues[k];
  return static_cast<int>(c.range(-300, 300));
}

G3Xcolor colour(illum_fuzz::Choices& c) {
  return G3Xcolor{static_cast<float>(number(c)), static_cast<float>(number(c)),
                  static_cast<float>(number(c)), static_cast<float>(number(c))};
}

G3Xpoint point(illum_fuzz::Choices& c) { return G3Xpoint{number(c), number(c), number(c)}; }

G3Xquat quat(illum_fuzz::Choices& c) {
  G3Xquat q;
  q.r = number(c);
  q.v = point(c);
  return q;
}

G3Xhmat matrix(illum_fuzz::Choices& c) {
  G3Xhmat m = g3x_Identity();
  for (int k = 0; k < 16; ++k)
    if (c.chance(1, 3)) m.m[k] = number(c);
  return m;
}

float squareMod(float x) { return x * x; }
float wildMod(float x) { return x * 1e30f; }

// A name for the controls (NULL now and then: the library must refuse it, not crash).
const char* name(illum_fuzz::Choices& c) { return c.chance(1, 8) ? nullptr : "p"; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  illum_fuzz::Choices c(data, size);
  G3Xcolor map[64];
  for (int calls = 0; calls < 64 && !c.exhausted(); ++calls) {
    const bool create = gControls < kMaxControls;
    switch (c.pick(40)) {
      // --- colours
      case 0:
        (void)g3x_rgba_hsva_4fv(colour(c));
        break;
      case 1:
        (void)g3x_hsva_rgba_4fv(colour(c));
        break;
      case 2: {
        const G3Xcolor k = colour(c);
        (void)g3x_hsva_rgba_4f(k.r, k.g, k.b, k.a);
        break;
      }
      case 3:
        (void)g3x_h110_rgba_1f(static_cast<float>(number(c)));
        break;
      case 4:
        g3x_ColorMapHSV360(map, static_cast<int>(c.range(-2, 64)));
        break;
      case 5: {
        const int n = static_cast<int>(c.range(-2, 64));
        const float v = static_cast<float>(number(c)), a = static_cast<float>(number(c));
        g3x_ColorMapHSV360_va(map, n, v, a);
        break;
      }
      case 6: {
        const int n = static_cast<int>(c.range(-2, 64));
        const float lo = static_cast<float>(number(c)), hi = static_cast<float>(number(c));
        g3x_ColorMapHSV360_interv(map, n, lo, hi);
        break;
      }
      case 7:
        g3x_ColorMapHSV360_modulate(map, static_cast<int>(c.range(-2, 64)),
                                    c.chance(1, 2) ? squareMod : wildMod);
        break;
      case 8:
        (void)g3x_ColorDist(colour(c), colour(c));
        break;
      case 9:
        (void)g3x_mapscal4(colour(c), static_cast<float>(number(c)));
        break;
      // --- trigonometric tables
      case 10:
        (void)g3x_Idxcos(integer(c)), (void)g3x_Idxsin(integer(c));
        break;
      case 11: {
        const double a = number(c);
        (void)g3x_Radcos(a), (void)g3x_Radsin(a);
        break;
      }
      case 12: {
        const double a = number(c);
        (void)g3x_Degcos(a), (void)g3x_Degsin(a);
        break;
      }
      // --- controls
      case 13:
      case 14: {
        const double lo = number(c), hi = number(c), mf = number(c);
        double* var = &gDoubles[c.pick(8)];
        *var = number(c);
        if (create) {
          const int id = c.chance(1, 2) ? g3x_CreateScrollh_d(name(c), var, lo, hi, mf, "i")
                                        : g3x_CreateScrollv_d(name(c), var, lo, hi, mf, nullptr);
          if (id >= 0) ++gControls, (void)g3x_GetScrollCursor(id);
        }
        break;
      }
      case 15: {
        const int lo = integer(c), hi = integer(c);
        const double mf = number(c);
        int* var = &gInts[c.pick(8)];
        *var = integer(c);
        if (create) {
          const int id = c.chance(1, 2) ? g3x_CreateScrollh_i(name(c), var, lo, hi, mf, "i")
                                        : g3x_CreateScrollv_i(name(c), var, lo, hi, mf, nullptr);
          if (id >= 0) ++gControls, (void)g3x_GetScrollCursor(id);
        }
        break;
      }
      case 16: {
        const double init = number(c);
        if (create) {
          const int id = c.chance(1, 2) ? g3x_CreateAnonymousScrollh(name(c), init, nullptr)
                                        : g3x_CreateAnonymousScrollv(name(c), init, "a");
          if (id >= 0) ++gControls, (void)g3x_GetScrollCursor(id);
        }
        break;
      }
      case 17:
        (void)g3x_GetScrollCursor(integer(c));
        break;
      case 18:
        g3x_SetScrollColor(integer(c), colour(c));
        break;
      case 19:
        g3x_SetScrollWidth(integer(c));
        break;
      case 20:
        if (create && g3x_CreateSwitch(name(c), c.chance(1, 8) ? nullptr : &gFlags[c.pick(4)], "s"))
          ++gControls;
        break;
      case 21:
        if (create && g3x_CreateButton(name(c), nullptr) >= 0) ++gControls;
        (void)g3x_GetButton(), (void)g3x_GetSwitch(), (void)g3x_GetPopUp();
        break;
      case 22: {
        const double step = number(c), lo = number(c), hi = number(c);
        const char mode =
            c.chance(1, 8) ? static_cast<char>(c.byte()) : (c.chance(1, 2) ? '+' : '*');
        double* var = &gDoubles[c.pick(8)];
        *var = number(c);
        if (create &&
            g3x_SetControlParameter_d(c.chance(1, 16) ? nullptr : var, name(c), step, lo, hi, mode))
          ++gControls;
        break;
      }
      case 23: {
        const int step = integer(c), lo = integer(c), hi = integer(c);
        const char mode =
            c.chance(1, 8) ? static_cast<char>(c.byte()) : (c.chance(1, 2) ? '+' : '*');
        int* var = &gInts[c.pick(8)];
        *var = integer(c);
        if (create &&
            g3x_SetControlParameter_i(c.chance(1, 16) ? nullptr : var, name(c), step, lo, hi, mode))
          ++gControls;
        break;
      }
      case 24:
      case 25: {
        static const int kKeys[] = {GLUT_KEY_LEFT, GLUT_KEY_RIGHT,   GLUT_KEY_UP,
                                    GLUT_KEY_DOWN, GLUT_KEY_PAGE_UP, GLUT_KEY_PAGE_DOWN,
                                    GLUT_KEY_HOME};
        for (int k = 1 + c.pick(8); k > 0; --k) g3x_ChangeControlParameter(kKeys[c.pick(7)]);
        break;
      }
      case 26:
        gDoubles[c.pick(8)] = number(c), gInts[c.pick(8)] = integer(c);
        break;
      // --- camera, light, background
      case 27:
        g3x_SetPerspective(number(c), number(c), number(c));
        break;
      case 28: {
        const double t = number(c), p = number(c), d = number(c);
        if (c.chance(1, 2))
          g3x_SetCameraSpheric4(t, p, d, point(c));
        else
          g3x_SetCameraSpheric3(t, p, d);
        break;
      }
      case 29: {
        const G3Xpoint pos = point(c), tar = point(c);
        g3x_SetCameraCartesian(pos, tar);
        break;
      }
      case 30:
        g3x_SetCameraTheta(number(c)), g3x_SetCameraPhi(number(c)), g3x_SetCameraDist(number(c));
        break;
      case 31:
        gTracked[c.pick(4)] = point(c);
        g3x_SetCameraTracking(&gTracked[c.pick(4)], &gTracked[c.pick(4)]);
        break;
      case 32: {
        const double t = number(c), p = number(c), d = number(c);
        g3x_SetLightSpheric(t, p, d);
        g3x_SetLightCartesian(point(c));
        break;
      }
      case 33: {
        const G3Xpoint a = point(c), d = point(c), s = point(c);
        g3x_SetLightAmbient(a.x, a.y, a.z), g3x_SetLightDiffuse(d.x, d.y, d.z);
        g3x_SetLightSpecular(s.x, s.y, s.z);
        g3x_SetSpotSteps(number(c), number(c), number(c));
        break;
      }
      case 34:
        g3x_SetBkgCol(number(c)), (void)g3x_GetBkgCol();
        break;
      // --- vectors, matrices, quaternions
      case 35: {
        G3Xvector v = point(c);
        (void)g3x_Normalize(&v), (void)g3x_NormalVector(point(c));
        (void)g3x_CosVect(point(c), point(c)), (void)g3x_SinVect(point(c), point(c));
        break;
      }
      case 36: {
        G3Xhmat inv;
        const G3Xhmat m = matrix(c);
        (void)g3x_Mat_Invert(m, &inv);
        (void)g3x_Mat_x_Point(m, point(c));
        break;
      }
      case 37: {
        const G3Xquat q = quat(c);
        (void)g3x_QuatNormalize(q), (void)g3x_QuatInv(q), (void)g3x_QuatToHmat2(q);
        (void)g3x_QuatRot2(q, point(c));
        break;
      }
      case 38: {
        const G3Xvector v = point(c), w = point(c);
        (void)g3x_QuatAlign(v, w);
        (void)g3x_AxeRadRot2(v, number(c), w);
        break;
      }
      default:
        (void)g3x_RotationX(number(c)), (void)g3x_RotationY(number(c)),
            (void)g3x_RotationZ(number(c));
        (void)g3x_Homothetie3d(number(c), number(c), number(c));
    }
  }
  return 0;
}
