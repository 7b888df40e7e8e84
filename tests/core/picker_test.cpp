// Exact picking in the core (illum/picker.h): points, normals and objects computed by hand.

#include "illum/picker.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "illum/primitives.h"
#include "illum/transform.h"

namespace illum {
namespace {

Camera lookingDown() {  // at (0,0,10) looking at the origin: forward is −z
  Camera c;
  c.position = glm::vec3(0, 0, 10);
  c.target = glm::vec3(0);
  c.up = glm::vec3(0, 1, 0);
  return c;
}

void expectVec(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Picker, SphereAlongItsAxis) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0), 1.0f, Material()));
  const Picker p(s);
  const auto h = p.pick(lookingDown(), Ray{glm::vec3(0, 0, 10), glm::vec3(0, 0, -1)});
  ASSERT_TRUE(h);
  expectVec(h->position, glm::vec3(0, 0, 1), 1e-6f);
  expectVec(h->normal, glm::vec3(0, 0, 1), 1e-6f);
  EXPECT_NEAR(h->t, 9.0f, 1e-5f);
  EXPECT_EQ(h->object, 0u);
}

TEST(Picker, SphereOffAxisGivesTheClosedFormPoint) {
  // Ray x = 0.6, y = 0 downwards meets the unit sphere at z = sqrt(1 − 0.36) = 0.8.
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0), 1.0f, Material()));
  const auto h = Picker(s).pick(lookingDown(), Ray{glm::vec3(0.6f, 0, 10), glm::vec3(0, 0, -1)});
  ASSERT_TRUE(h);
  expectVec(h->position, glm::vec3(0.6f, 0, 0.8f), 1e-6f);
  expectVec(h->normal, glm::vec3(0.6f, 0, 0.8f), 1e-6f);
}

TEST(Picker, EllipsoidNormalIsTheInverseTranspose) {
  // The unit sphere scaled by (2,1,1): at the point (sqrt 2, 0, sqrt(1/2)) the normal is
  // proportional to (x/4, 0, z) = (sqrt2/4, 0, sqrt(1/2)).
  Scene s;
  Object e = Object::sphere(glm::vec3(0), 1.0f, Material());
  e.worldFromObject = scaling(glm::vec3(2, 1, 1));
  s.objects.push_back(e);
  const float x = std::sqrt(2.0f);
  const auto h = Picker(s).pick(lookingDown(), Ray{glm::vec3(x, 0, 10), glm::vec3(0, 0, -1)});
  ASSERT_TRUE(h);
  expectVec(h->position, glm::vec3(x, 0, std::sqrt(0.5f)), 1e-5f);
  expectVec(h->normal, glm::normalize(glm::vec3(x / 4, 0, std::sqrt(0.5f))), 1e-5f);
}

TEST(Picker, NearestOfTwoObjectsAndTheMeshNormalFacesTheRay) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0, 0, -3), 1.0f, Material()));
  Object quad;  // a plane at z = 1, 2 x 2
  quad.kind = Object::Kind::Mesh;
  quad.mesh = makePlane(2.0f, 1);
  quad.worldFromObject = translation(glm::vec3(0, 0, 1));
  s.objects.push_back(quad);
  const Picker p(s);
  const auto h = p.pick(lookingDown(), Ray{glm::vec3(0.25f, 0.5f, 10), glm::vec3(0, 0, -1)});
  ASSERT_TRUE(h);
  EXPECT_EQ(h->object, 1u);
  expectVec(h->position, glm::vec3(0.25f, 0.5f, 1), 1e-6f);
  expectVec(h->normal, glm::vec3(0, 0, 1), 1e-6f);
  // From below, the plane's normal turns towards the ray's origin.
  Camera below = lookingDown();
  below.position = glm::vec3(0, 0, -10);
  const auto u = p.pick(below, Ray{glm::vec3(2.5f, 0, -10), glm::vec3(0, 0, 1)});
  EXPECT_FALSE(u);  // beside both objects
  const auto w = p.pick(below, Ray{glm::vec3(0.5f, 0, -10), glm::vec3(0, 0, 1)});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->object, 0u);  // the sphere at z = -3 comes first from below
  expectVec(w->normal, glm::normalize(glm::vec3(0.5f, 0, -std::sqrt(0.75f))), 1e-5f);
}

TEST(Picker, DepthIsClippedToNearAndFar) {
  Scene s;
  s.objects.push_back(Object::sphere(glm::vec3(0), 1.0f, Material()));
  Camera c = lookingDown();
  c.near = 9.5f;  // the sphere's top (depth 9) is in front of the near plane: the back (11) is seen
  auto h = Picker(s).pick(c, Ray{glm::vec3(0, 0, 10), glm::vec3(0, 0, -1)});
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->position.z, -1.0f, 1e-6f);
  c.far = 10.5f;  // and now neither
  EXPECT_FALSE(Picker(s).pick(c, Ray{glm::vec3(0, 0, 10), glm::vec3(0, 0, -1)}));
  // A ray going backwards from the camera sees nothing.
  EXPECT_FALSE(Picker(s).pick(lookingDown(), Ray{glm::vec3(0, 0, 10), glm::vec3(0, 0, 1)}));
}

}  // namespace
}  // namespace illum
