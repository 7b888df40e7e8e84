// libg3x compatibility layer: RGBA colours, HSV conversions and colour maps (see
// include/g3x/g3x_colors.h).
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "g3x/g3x_colors.h"

namespace {

G3Xcolor rgba(float r, float g, float b, float a) {
  G3Xcolor c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

// HSV -> RGB with h taken modulo 1 (standard hexcone model).
G3Xcolor hsvToRgb(float h, float s, float v, float a) {
  double hh = std::isfinite(h) ? std::fmod(static_cast<double>(h), 1.0) : 0.0;
  if (hh < 0.0) hh += 1.0;
  hh *= 6.0;
  if (!(hh < 6.0)) hh = 0.0;  // a tiny negative h rounds to 1 above: that is red again
  const int sector = static_cast<int>(hh);
  const double f = hh - sector;
  const double p = v * (1.0 - s);
  const double q = v * (1.0 - s * f);
  const double t = v * (1.0 - s * (1.0 - f));
  // The six sectors: red -> yellow -> green -> cyan -> blue -> magenta -> red.
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  const double r = rgb[sector][0], g = rgb[sector][1], b = rgb[sector][2];
  return rgba(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), a);
}

// libg3x's colour-map ramp: sector k = (int)h of the six, x = (h - k)^2 (or mod(x)), the
// rising channel x·v, the falling one v - x·v (libg3x's g3x_ColorMapHSV360_va and variants).
G3Xcolor ramp(float h, float v, float a, float (*mod)(float)) {
  if (!std::isfinite(h)) h = 0.f;
  // Beyond ±1e9 every sector is the last one anyway; the clamp keeps (int)h defined.
  h = std::clamp(h, -1e9f, 1e9f);
  const int k = static_cast<int>(h);
  float x = (h - k) * (h - k);
  if (mod) x = mod(x);
  x *= v;
  switch (k) {
    case 0:
      return rgba(v, x, 0.f, a);
    case 1:
      return rgba(v - x, v, 0.f, a);
    case 2:
      return rgba(0.f, v, x, a);
    case 3:
      return rgba(0.f, v - x, v, a);
    case 4:
      return rgba(x, 0.f, v, a);
    default:
      return rgba(v, 0.f, v - x, a);
  }
}

}  // namespace

extern "C" {

void g3x_Color3fv(G3Xcolor c) { glColor3f(c.r, c.g, c.b); }

void g3x_Color3v(G3Xcolor c) { glColor3f(c.r, c.g, c.b); }

void g3x_Color4fv(G3Xcolor c) { glColor4f(c.r, c.g, c.b, c.a); }

G3Xcolor g3x_mapscal4(G3Xcolor c, float k) { return rgba(k * c.r, k * c.g, k * c.b, k * c.a); }

G3Xcolor g3x_mapvect4(G3Xcolor c, G3Xcolor m) {
  return rgba(c.r * m.r, c.g * m.g, c.b * m.b, c.a * m.a);
}

G3Xcolor g3x_Color_NegRGB(G3Xcolor c) { return rgba(1.f - c.r, 1.f - c.g, 1.f - c.b, c.a); }

G3Xcolor g3x_Color_NegRGBA(G3Xcolor c) { return rgba(1.f - c.r, 1.f - c.g, 1.f - c.b, 1.f - c.a); }

double g3x_ColorDist(G3Xcolor c1, G3Xcolor c2) {
  const double dr = std::fabs(static_cast<double>(c1.r) - c2.r);
  const double dg = std::fabs(static_cast<double>(c1.g) - c2.g);
  const double db = std::fabs(static_cast<double>(c1.b) - c2.b);
  return MAX3(dr, dg, db);
}

G3Xcolor g3x_rgba_hsva_4fv(G3Xcolor c) {
  const double r = c.r, g = c.g, b = c.b;
  const double max = MAX3(r, g, b), min = MIN3(r, g, b);
  const double delta = max - min;
  double h = 0.0, s = 0.0;
  if (delta > 0.0) {
    if (max == r) {
      h = (g - b) / delta;  // in [-1, 1]
      if (h < 0.0) h += 6.0;
    } else if (max == g) {
      h = 2.0 + (b - r) / delta;
    } else {
      h = 4.0 + (r - g) / delta;
    }
    h /= 6.0;
    if (h >= 1.0) h -= 1.0;
    s = delta / max;
  }
  return rgba(static_cast<float>(h), static_cast<float>(s), static_cast<float>(max), c.a);
}

G3Xcolor g3x_hsva_rgba_4fv(G3Xcolor hsva) { return hsvToRgb(hsva.r, hsva.g, hsva.b, hsva.a); }

G3Xcolor g3x_hsva_rgba_4f(float h, float s, float v, float a) { return hsvToRgb(h, s, v, a); }

G3Xcolor g3x_h110_rgba_1f(float h) { return hsvToRgb(h, 1.f, 1.f, 0.f); }

void g3x_ColorMapHSV360(G3Xcolor* map, int n) {
  for (int i = 0; i < n; ++i)
    map[i] = hsvToRgb(static_cast<float>(static_cast<double>(i) / n), 1.f, 1.f, 0.f);
}

void g3x_ColorMapHSV360_va(G3Xcolor* map, int n, float v, float a) {
  for (int i = 0; i < n; ++i) map[i] = ramp(static_cast<float>(6.0 * i / n), v, a, nullptr);
}

void g3x_ColorMapHSV360_interv(G3Xcolor* map, int n, float min, float max) {
  for (int i = 0; i < n; ++i) {
    const float h = 6.0f * (min + (static_cast<float>(i) / (static_cast<float>(n) * max) - min));
    map[i] = ramp(h, 1.f, 0.f, nullptr);
  }
}

void g3x_ColorMapHSV360_modulate(G3Xcolor* map, int n, float (*mod_func)(float)) {
  for (int i = 0; i < n; ++i) map[i] = ramp(static_cast<float>(6.0 * i / n), 1.f, 0.f, mod_func);
}

void g3x_SetIndexColor(G3Xcolor* map, int idx, G3Xcolor col) { map[idx] = col; }

}  // extern "C"
