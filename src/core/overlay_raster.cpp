// Overlays rasterised into traced pictures (illum/overlay_raster.h).

#include "illum/overlay_raster.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>
#include <limits>

// Every overlay is clipped to the view frustum, widened by a guard band, before any pixel
// loop: lines by Liang–Barsky in homogeneous clip space (which also cuts what lies behind the
// eye), points by their square. The clipping is done in double, so that coordinates up to
// FLT_MAX neither overflow nor lose the line. Where nothing but the near plane cuts a line,
// and for points, the float projection the renderer always used is drawn when it agrees with
// the double one within a pixel, so ordinary overlays keep exactly their pixels; otherwise
// the clipped double projection is. Pixel loops only visit the image, and a float becomes an
// int only once clamped to it.

namespace illum {
namespace {

// How far outside the image (in pixels) the side planes of the clipping frustum lie, a guard
// band as GPUs have: a line clipped there still reaches every pixel centre of the image (a
// pixel would be enough), and lines that end within it are not clipped, so they keep the
// float projection, and the pixels, they always had.
constexpr double kGuardBandPx = 256.0;

// A point in screen space (pixels, y down) with its eye-space depth.
struct ScreenPoint {
  float x, y, depth;
};

// The projection as the renderer has always computed it, in float.
struct FloatView {
  glm::vec3 r, u, f, eye;
  float tanHalf, aspect;
  int W, H;

  float depthOf(glm::vec3 p) const { return glm::dot(p - eye, f); }
  ScreenPoint project(glm::vec3 p) const {
    const glm::vec3 d = p - eye;
    const float z = glm::dot(d, f);
    const float ndcX = glm::dot(d, r) / (z * tanHalf * aspect);
    const float ndcY = glm::dot(d, u) / (z * tanHalf);
    return {(ndcX + 1.0f) * 0.5f * W, (1.0f - ndcY) * 0.5f * H, z};
  }
};

// A point (or, without the translation, a direction) in homogeneous clip space. With
// gluPerspective, up to a positive factor per axis and the depth mapping: x = x_eye /
// (tan(fovy/2)·aspect), y = y_eye / tan(fovy/2), w = -z_eye the depth along the view axis;
// the image is |x| <= w, |y| <= w.
struct ClipPoint {
  double x, y, w;
};

bool finite(const ClipPoint& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.w);
}

// A double as a float, clamped to the float range (a double beyond it has no float value).
float toFloat(double v) {
  const double m = std::numeric_limits<float>::max();
  return static_cast<float>(std::min(m, std::max(-m, v)));
}

// The same projection in double, for clipping.
struct ClipView {
  glm::dvec3 r, u, f, eye;
  double tanHalf, aspect;
  double near, far;  // near > 0, so that w > 0 inside the frustum
  double kx, ky;     // the side planes |x| <= kx·w, |y| <= ky·w include the guard band
  int W, H;

  ClipPoint direction(glm::dvec3 d) const {
    return {glm::dot(d, r) / (tanHalf * aspect), glm::dot(d, u) / tanHalf, glm::dot(d, f)};
  }
  ClipPoint clip(glm::dvec3 p) const { return direction(p - eye); }
  // Screen position of a clip point on or in front of the near plane (w below near only
  // by rounding is taken as near).
  ScreenPoint screen(const ClipPoint& c) const {
    const double w = std::max(c.w, near);
    return {toFloat((c.x / w + 1.0) * 0.5 * W), toFloat((1.0 - c.y / w) * 0.5 * H), toFloat(w)};
  }
};

// The float projection is used where it is finite and within a pixel (and 1e-4 in relative
// depth) of the double one: the same picture as always for ordinary coordinates.
bool agrees(const ScreenPoint& fp, const ScreenPoint& dp) {
  return std::abs(fp.x - dp.x) <= 1.0f && std::abs(fp.y - dp.y) <= 1.0f &&
         std::abs(fp.depth - dp.depth) <= 1e-4f * std::abs(dp.depth);
}

// A segment in clip space as anchor + s·dir, s in [s0, s1] the world distance from the
// anchor. The anchor is the point of the line nearest the eye: the part of the line that can
// be seen then has small coordinates, and small parameters, even when the ends are at 1e38
// (parameters in [0, 1] from one end would lose it: 1e-16 of the length is 1e22 there).
struct ClipSegment {
  ClipPoint anchor, dir;
  double s0, s1;
  bool cutBesidesNear = false;  // a side or the far plane moved an end
};

ClipPoint at(const ClipSegment& l, double s) {
  return {l.anchor.x + s * l.dir.x, l.anchor.y + s * l.dir.y, l.anchor.w + s * l.dir.w};
}

// The segment a-b in clip space; false when it is a point.
bool clipSegment(const ClipView& v, glm::dvec3 a, glm::dvec3 b, ClipSegment& l) {
  const glm::dvec3 d = b - a;
  const double dd = glm::dot(d, d);
  if (!(dd > 0.0)) return false;
  // The foot of the perpendicular from the eye, p = a + t·d with t = (eye − a)·d / d·d; each
  // pass moves p along the line by the error of the last (relative 1e-16), three are plenty.
  glm::dvec3 p = a;
  for (int pass = 0; pass < 3; ++pass) p += (glm::dot(v.eye - p, d) / dd) * d;
  const glm::dvec3 unit = d / std::sqrt(dd);
  l.anchor = v.clip(p);
  l.dir = v.direction(unit);
  l.s0 = glm::dot(a - p, unit);
  l.s1 = glm::dot(b - p, unit);
  return finite(l.anchor) && finite(l.dir) && std::isfinite(l.s0) && std::isfinite(l.s1);
}

// Liang–Barsky (Liang & Barsky 1984), in homogeneous clip space (Blinn & Newell 1978): a
// plane keeps q + s·p >= 0, so for p > 0 the segment starts at s >= -q/p, for p < 0 it ends
// at s <= -q/p. Returns false when nothing is left.
bool clipToPlane(double p, double q, bool isNear, ClipSegment& l) {
  if (p == 0.0) return q >= 0.0;  // parallel to the plane: all in or all out
  const double s = -q / p;
  if (p > 0.0 && s > l.s0) l.s0 = s, l.cutBesidesNear |= !isNear;
  if (p < 0.0 && s < l.s1) l.s1 = s, l.cutBesidesNear |= !isNear;
  return l.s0 <= l.s1;
}

bool clipToFrustum(const ClipView& v, ClipSegment& l) {
  const ClipPoint &c = l.anchor, &d = l.dir;
  // The six planes: w >= near, w <= far, kx·w ± x >= 0, ky·w ± y >= 0.
  return clipToPlane(d.w, c.w - v.near, true, l) && clipToPlane(-d.w, v.far - c.w, false, l) &&
         clipToPlane(v.kx * d.w - d.x, v.kx * c.w - c.x, false, l) &&
         clipToPlane(v.kx * d.w + d.x, v.kx * c.w + c.x, false, l) &&
         clipToPlane(v.ky * d.w - d.y, v.ky * c.w - c.y, false, l) &&
         clipToPlane(v.ky * d.w + d.y, v.ky * c.w + c.y, false, l);
}

// The renderer's float path for a segment: clip to the near and far planes in eye space,
// project. Returns false where it would draw nothing.
bool floatSegment(const FloatView& v, float near, float far, glm::vec3 a, glm::vec3 b,
                  ScreenPoint& p, ScreenPoint& q) {
  float da = v.depthOf(a), db = v.depthOf(b);
  if (!(da >= near || db >= near) || !(da <= far || db <= far)) return false;
  if (da < near) a = a + (b - a) * ((near - da) / (db - da)), da = near;
  if (db < near) b = b + (a - b) * ((near - db) / (da - db)), db = near;
  p = v.project(a), q = v.project(b);
  return true;
}

// `v` as an int in [lo, hi] (NaN gives lo): no float to int conversion out of range.
int clampToInt(float v, int lo, int hi) {
  if (!(v >= static_cast<float>(lo))) return lo;
  if (!(v <= static_cast<float>(hi))) return hi;
  return static_cast<int>(v);
}

// The rows of the picture that `img` holds: rows [y0, y0 + img.height) of a picture `height`
// rows high (all of it, unless the renderer works in bands).
struct Rows {
  int y0, height;
};

void plot(Image& img, const std::vector<float>& depth, const OverlayGeometry& o, const Rows& rows,
          int x, int y, float z, glm::vec3 color) {
  y -= rows.y0;
  if (y < 0 || y >= img.height) return;  // another band's row
  const std::size_t k = static_cast<std::size_t>(y) * img.width + x;
  if (!o.onTop && z > depth[k]) return;  // GL_LEQUAL against the surface
  img.pixels[k] = color;
}

// A segment between two screen points, as GL rasterises lines: one fragment per
// pixel centre along the major axis in [start, end), on the row or column the line crosses
// there; the depth is interpolated as 1/z, which is linear in screen space.
void drawSegment(Image& img, const std::vector<float>& depth, const OverlayGeometry& o,
                 const Rows& rows, const ScreenPoint& p, const ScreenPoint& q, glm::vec3 color) {
  const float dx = q.x - p.x, dy = q.y - p.y;
  const bool xMajor = std::abs(dx) >= std::abs(dy);
  const float len = xMajor ? dx : dy;
  if (!(len != 0.0f)) return;
  const int major = xMajor ? img.width : rows.height, minorSize = xMajor ? rows.height : img.width;
  const float a0 = xMajor ? p.x : p.y, a1 = xMajor ? q.x : q.y;
  // Pixel centres i + 0.5 in [min, max) along the major axis, within the image (and, for a
  // line along the rows, within the band).
  int first = clampToInt(std::ceil(std::min(a0, a1) - 0.5f), 0, major);
  int last = clampToInt(std::ceil(std::max(a0, a1) - 0.5f), 0, major) - 1;
  if (!xMajor) {
    first = std::max(first, rows.y0);
    last = std::min(last, rows.y0 + img.height - 1);
  }
  for (int i = first; i <= last; ++i) {
    const float t = (i + 0.5f - a0) / len;
    if (t < 0.0f || t > 1.0f) continue;
    const float minor = xMajor ? p.y + t * dy : p.x + t * dx;
    if (!(minor >= 0.0f && minor < static_cast<float>(minorSize))) continue;
    const int m = static_cast<int>(std::floor(minor));
    const float z = 1.0f / ((1.0f - t) / p.depth + t / q.depth);
    if (xMajor)
      plot(img, depth, o, rows, i, m, z, color);
    else
      plot(img, depth, o, rows, m, i, z, color);
  }
}

// A segment a-b clipped to the frustum and drawn.
void drawLine(Image& img, const std::vector<float>& depth, const OverlayGeometry& o,
              const Rows& rows, const FloatView& fv, const ClipView& cv, glm::vec3 a, glm::vec3 b,
              glm::vec3 color) {
  ClipSegment l;
  if (!clipSegment(cv, a, b, l)) return;
  const double s0 = l.s0, s1 = l.s1;
  if (!clipToFrustum(cv, l)) return;
  // Ends that were not moved are projected from the given points.
  ScreenPoint p = cv.screen(l.s0 > s0 ? at(l, l.s0) : cv.clip(a));
  ScreenPoint q = cv.screen(l.s1 < s1 ? at(l, l.s1) : cv.clip(b));
  ScreenPoint fp, fq;
  if (!l.cutBesidesNear &&
      floatSegment(fv, static_cast<float>(cv.near), static_cast<float>(cv.far), a, b, fp, fq) &&
      agrees(fp, p) && agrees(fq, q))
    p = fp, q = fq;
  drawSegment(img, depth, o, rows, p, q, color);
}

// A square point of side pointSize: the pixel centres inside it (x + 0.5 in [x - h, x + h)),
// within the image. Points outside [near, far] are not drawn.
void drawPoint(Image& img, const std::vector<float>& depth, const OverlayGeometry& o,
               const Rows& rows, const FloatView& fv, const ClipView& cv, const OverlayVertex& pt) {
  const ClipPoint c = cv.clip(pt.position);
  if (!finite(c)) return;
  ScreenPoint p = cv.screen(c);
  if (fv.depthOf(pt.position) > 0.0f && agrees(fv.project(pt.position), p))
    p = fv.project(pt.position);  // the float projection, as always drawn
  else if (!(c.w >= cv.near && c.w <= cv.far))
    return;  // (screen() took a w below near as near)
  if (!(p.depth >= cv.near && p.depth <= cv.far)) return;
  const float h = 0.5f * o.pointSize;
  if (!(p.x + h >= 0.0f && p.x - h <= img.width && p.y + h >= 0.0f && p.y - h <= rows.height))
    return;  // the square does not touch the image
  const int x0 = clampToInt(std::ceil(p.x - h - 0.5f), 0, img.width);
  const int y0 = std::max(clampToInt(std::ceil(p.y - h - 0.5f), 0, rows.height), rows.y0);
  const int y1 = std::min(rows.height, rows.y0 + img.height);
  for (int y = y0; y < y1 && y + 0.5f < p.y + h; ++y)
    for (int x = x0; x < img.width && x + 0.5f < p.x + h; ++x)
      plot(img, depth, o, rows, x, y, p.depth, pt.color);
}

}  // namespace

void rasterizeOverlay(Image& img, const std::vector<float>& depth, const Camera& camera,
                      const OverlayGeometry& o, int pictureHeight, int y0) {
  const Rows rows{y0, pictureHeight > 0 ? pictureHeight : img.height};
  FloatView fv;
  camera.basis(fv.r, fv.u, fv.f);
  fv.eye = camera.position;
  fv.tanHalf = std::tan(glm::radians(camera.fovy) * 0.5f);
  fv.W = img.width;
  fv.H = rows.height;
  fv.aspect = static_cast<float>(fv.W) / fv.H;

  ClipView cv;
  cv.r = fv.r, cv.u = fv.u, cv.f = fv.f, cv.eye = fv.eye;
  cv.tanHalf = std::tan(glm::radians(static_cast<double>(camera.fovy)) * 0.5);
  cv.W = img.width;
  cv.H = rows.height;
  cv.aspect = static_cast<double>(cv.W) / cv.H;
  cv.near = std::max(static_cast<double>(camera.near), std::numeric_limits<double>::min());
  cv.far = camera.far;
  // Screen x in [-g, W + g] is NDC x in [-1 - 2g/W, 1 + 2g/W]; the same for y.
  cv.kx = 1.0 + 2.0 * kGuardBandPx / cv.W;
  cv.ky = 1.0 + 2.0 * kGuardBandPx / cv.H;

  for (std::size_t s = 0; s + 1 < o.lines.size(); s += 2)
    drawLine(img, depth, o, rows, fv, cv, o.lines[s].position, o.lines[s + 1].position,
             o.lines[s].color);
  for (const OverlayVertex& pt : o.points) drawPoint(img, depth, o, rows, fv, cv, pt);
}

}  // namespace illum
