// Overlays clipped to the view before any pixel loop (issue 11): far off-screen points, lines
// of length 1e38, lines behind the eye or crossing the near plane, overlays at the image
// border. Each picture is compared with a closed form or with the same overlay clipped by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/trigonometric.hpp>
#include <set>
#include <utility>

#include "illum/cpu/render.h"
#include "illum/primitives.h"

using namespace illum;

namespace {

constexpr int kW = 64, kH = 48;

Image renderSmall(const Scene& s) { return render(s, RenderOptions(kW, kH)); }

Scene withoutOverlays(Scene s) {
  s.overlays.clear();
  return s;
}

OverlayItem line(glm::vec3 from, glm::vec3 to, glm::vec3 color = glm::vec3(1.0f)) {
  OverlayItem it;
  it.kind = OverlayItem::Kind::Line;
  it.from = from;
  it.to = to;
  it.color = color;
  return it;
}

OverlayItem point(glm::vec3 p, glm::vec3 color = glm::vec3(1.0f)) {
  OverlayItem it;
  it.kind = OverlayItem::Kind::Point;
  it.from = p;
  it.color = color;
  return it;
}

// Seen from (5,0,0) towards the origin: right is +y, up is +z, depth is 5 - x.
Scene lookingAlongMinusX() {
  Scene s;
  s.camera.position = glm::vec3(5.0f, 0.0f, 0.0f);
  s.camera.target = glm::vec3(0.0f);
  return s;
}

// The world point of the plane x = 0 (depth 5 in lookingAlongMinusX) that projects to the
// image point (sx, sy) in pixels: the inverse of the projection of Camera::project.
glm::vec3 atScreen(const Scene& s, double sx, double sy) {
  const double tanHalf = std::tan(glm::radians(static_cast<double>(s.camera.fovy)) * 0.5);
  const double aspect = static_cast<double>(kW) / kH, depth = 5.0;
  return glm::vec3(0.0f, static_cast<float>((2.0 * sx / kW - 1.0) * depth * tanHalf * aspect),
                   static_cast<float>((1.0 - 2.0 * sy / kH) * depth * tanHalf));
}

// The pixels (x, y) of `img` that are not the black background.
std::set<std::pair<int, int>> drawn(const Image& img) {
  std::set<std::pair<int, int>> out;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != glm::vec3(0.0f)) out.insert({x, y});
  return out;
}

// Every drawn pixel of `a` has a pixel of the same colour in `b` at most `tol` pixels away
// (in x and in y).
void expectEachNear(const Image& a, const Image& b, int tol) {
  for (const auto& [x, y] : drawn(a)) {
    bool found = false;
    for (int j = std::max(0, y - tol); j <= std::min(b.height - 1, y + tol) && !found; ++j)
      for (int i = std::max(0, x - tol); i <= std::min(b.width - 1, x + tol) && !found; ++i)
        found = b.at(i, j) == a.at(x, y);
    EXPECT_TRUE(found) << "pixel (" << x << ", " << y << ")";
  }
}

// The same pixels within `tol` px both ways, and about as many of them.
void expectSamePictureWithin(const Image& a, const Image& b, int tol) {
  expectEachNear(a, b, tol);
  expectEachNear(b, a, tol);
  const double na = static_cast<double>(drawn(a).size()), nb = static_cast<double>(drawn(b).size());
  EXPECT_NEAR(na, nb, 0.1 * std::max(na, nb) + 2);
}

void expectSameImage(const Image& a, const Image& b) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (std::size_t k = 0; k < a.pixels.size(); ++k)
    ASSERT_EQ(a.pixels[k], b.pixels[k]) << "pixel " << k % a.width << ", " << k / a.width;
}

}  // namespace

// The issue's reproducers are built in code: the scene reader may refuse such coordinates,
// but scenes made in C++ (or by the libg3x layer) reach the renderer as they are.

TEST(OverlayClip, IssueReproducerPointFarOffScreenDrawsNothing) {
  // {"camera": {"position": [0,0,5], "target": [0,0,0]},
  //  "overlays": [{"type": "point", "position": [1e9,0,0]}]}
  // x = 1e9 at depth 5 is ~1e9 px right of the image: the square of side 6 cannot touch it.
  Scene s;
  s.camera.position = glm::vec3(0.0f, 0.0f, 5.0f);
  s.overlays = {point({1e9f, 0, 0})};
  expectSameImage(renderSmall(s), renderSmall(withoutOverlays(s)));
}

TEST(OverlayClip, IssueReproducerHugeArrowIsClippedAway) {
  // {"camera": {"position": [0,0.5,0]},
  //  "overlays": [{"type": "arrow", "from": [0,-3e38,0], "to": [0,0,3e38]}]}
  // The shaft is the line z = y + 3e38 (x = 0): where its depth -y + 0.5 is at most far =
  // 100, its height z is about 3e38, far above the view; the head is at z = 3e38 (or NaN, as
  // its length overflows): nothing of it can be seen.
  Scene s;
  s.camera.position = glm::vec3(0.0f, 0.5f, 0.0f);
  OverlayItem arrow = line({0, -3e38f, 0}, {0, 0, 3e38f});
  arrow.kind = OverlayItem::Kind::Arrow;
  s.overlays = {arrow};
  expectSameImage(renderSmall(s), renderSmall(withoutOverlays(s)));
}

TEST(OverlayClip, HugeLinesDrawTheLinesClippedByHand) {
  // Seen from (0,0.5,0) towards the origin (depth 0.5 - y): a horizontal line and a slanted
  // one (slope 1/4) through (0,-5,0), at depth 5.5, with ends at ±3e38 against the same lines
  // clipped by hand to ±50 (far outside the view, 5.5·tan 20°·4/3 = 2.7 wide each side).
  // Tolerance: 1 px in x and y.
  const float big = 3e38f, slope = 7.5e37f / big;  // the float ends' slope, ~0.25
  Scene huge;
  huge.camera.position = glm::vec3(0.0f, 0.5f, 0.0f);
  Scene byHand = huge;
  huge.overlays = {line({-big, -5, 0}, {big, -5, 0}, {1, 0, 0}),
                   line({-big, -5, -7.5e37f}, {big, -5, 7.5e37f}, {0, 1, 0})};
  byHand.overlays = {line({-50, -5, 0}, {50, -5, 0}, {1, 0, 0}),
                     line({-50, -5, -50 * slope}, {50, -5, 50 * slope}, {0, 1, 0})};
  const Image a = renderSmall(huge), b = renderSmall(byHand);
  EXPECT_GE(drawn(b).size(), static_cast<std::size_t>(kW));  // both lines cross the picture
  expectSamePictureWithin(a, b, 1);
}

TEST(OverlayClip, HugeAxesDrawTheAxesClippedByHand) {
  // Axes of length 3e38 at the origin, from (5,5,5): each axis leaves the view behind the
  // eye (depth (15 - x)/√3 for the x axis), and its head is far behind it. The same as the
  // three shafts drawn to 20 (also behind the eye). Tolerance: 1 px in x and y.
  Scene huge;
  huge.overlays.push_back(OverlayItem{OverlayItem::Kind::Axes, glm::vec3(0.0f), glm::vec3(0.0f),
                                      glm::vec3(1.0f), 3e38f});
  Scene byHand;
  const OverlayGeometry g = overlayGeometry(huge.overlays);  // the axes' colours
  byHand.overlays = {line({0, 0, 0}, {20, 0, 0}, g.lines[0].color),
                     line({0, 0, 0}, {0, 20, 0}, g.lines[10].color),
                     line({0, 0, 0}, {0, 0, 20}, g.lines[20].color)};
  const Image a = renderSmall(huge), b = renderSmall(byHand);
  EXPECT_GE(drawn(b).size(), static_cast<std::size_t>(kH));
  expectSamePictureWithin(a, b, 1);
}

TEST(OverlayClip, HugeLineIsHiddenBehindASurfaceLikeAShortOne) {
  // A horizontal line through the centre of a unit sphere, seen from (5,0,0): inside the
  // silhouette the sphere (depth ≥ 4) hides the line (depth 5); outside it the line shows.
  // The line's ends at ±3e38 or at ±50 give the same pixels (1 px tolerance).
  Scene huge = lookingAlongMinusX();
  huge.objects.push_back(Object::sphere(glm::vec3(0.0f), 1.0f, Material()));
  Scene byHand = huge;
  huge.overlays = {line({0, -3e38f, 0}, {0, 3e38f, 0}, {1, 0, 1})};
  byHand.overlays = {line({0, -50, 0}, {0, 50, 0}, {1, 0, 1})};
  const Image a = renderSmall(huge), b = renderSmall(byHand);
  const glm::vec3 magenta(1, 0, 1);
  for (const Image* img : {&a, &b}) {
    int row = -1;  // the line's row, from a column at the left edge, outside the sphere
    for (int y = 0; y < kH; ++y)
      if (img->at(0, y) == magenta) row = y;
    ASSERT_GE(row, 0);
    EXPECT_EQ(img->at(kW - 1, row), magenta);
    EXPECT_NE(img->at(kW / 2, row), magenta);  // the centre of the sphere hides it
  }
  expectSamePictureWithin(a, b, 1);
}

TEST(OverlayClip, LineCrossingTheNearPlaneFromBehindTheEye) {
  // From (8,1,-1), 3 behind the eye, to (0,-1,0.5) at depth 5: it enters the view at the
  // near plane (depth 1, x = 4), at (4, 0, -0.25), half-way. The picture is that of the line
  // clipped there by hand, and it is not empty.
  Scene crossing = lookingAlongMinusX();
  Scene byHand = crossing;
  crossing.overlays = {line({8, 1, -1}, {0, -1, 0.5f})};
  byHand.overlays = {line({4, 0, -0.25f}, {0, -1, 0.5f})};
  const Image a = renderSmall(crossing);
  EXPECT_GT(drawn(a).size(), 10u);
  expectSameImage(a, renderSmall(byHand));
}

TEST(OverlayClip, LinesAndPointsBehindTheEyeDrawNothing) {
  Scene s = lookingAlongMinusX();
  s.overlays = {line({8, 1, -1}, {7, -1, 1}), line({1e30f, 0, 0}, {6, 0, 0}),
                line({3e38f, -3e38f, 3e38f}, {3e38f, 3e38f, -3e38f}), point({6, 0, 0}),
                point({3e38f, 1, 1})};
  expectSameImage(renderSmall(s), renderSmall(withoutOverlays(s)));
}

TEST(OverlayClip, LineFromBorderToBorderDrawsEveryColumn) {
  // A horizontal line on the centre of row 10 from the left edge x = 0 to the right edge
  // x = W: the pixel centres i + 0.5 in [0, W) are every column; the same with its ends
  // 1e6 px outside the image on both sides. Nothing else is drawn.
  for (double outside : {0.0, 1e6}) {
    SCOPED_TRACE(outside);
    Scene s = lookingAlongMinusX();
    s.overlays = {line(atScreen(s, -outside, 10.5), atScreen(s, kW + outside, 10.5))};
    std::set<std::pair<int, int>> expected;
    for (int x = 0; x < kW; ++x) expected.insert({x, 10});
    EXPECT_EQ(drawn(renderSmall(s)), expected);
  }
}

TEST(OverlayClip, LineInsideTheImageDrawsItsPixelCentres) {
  // From x = 2.2 to x = 10.2 on the centre of row 5: columns 2..9 (centres 2.5..9.5 lie in
  // [2.2, 10.2)), one vertical line on column 30 from y = 0 to y = H: every row.
  Scene s = lookingAlongMinusX();
  s.overlays = {line(atScreen(s, 2.2, 5.5), atScreen(s, 10.2, 5.5)),
                line(atScreen(s, 30.5, 0.0), atScreen(s, 30.5, kH))};
  std::set<std::pair<int, int>> expected;
  for (int x = 2; x <= 9; ++x) expected.insert({x, 5});
  for (int y = 0; y < kH; ++y) expected.insert({30, y});
  EXPECT_EQ(drawn(renderSmall(s)), expected);
}

TEST(OverlayClip, PointsAtTheImageBorder) {
  // Squares of side 6 (the default point size) centred on the corners (0,0) and (W,H) keep
  // the 3x3 pixels inside the image; one centred at x = -2.4 reaches column 0 (centre 0.5
  // < 0.6), one at x = -3.2 reaches nothing (its right side is at -0.2).
  Scene s = lookingAlongMinusX();
  s.overlays = {point(atScreen(s, 0.0, 0.0)), point(atScreen(s, kW, kH)),
                point(atScreen(s, -2.4, 20.0)), point(atScreen(s, -3.2, 30.0))};
  std::set<std::pair<int, int>> expected;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      expected.insert({i, j});
      expected.insert({kW - 3 + i, kH - 3 + j});
    }
  for (int y = 17; y < 23; ++y) expected.insert({0, y});  // centres 17.5..22.5 in [17, 23)
  EXPECT_EQ(drawn(renderSmall(s)), expected);
}
