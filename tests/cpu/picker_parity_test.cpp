// The core's exact picker against the CPU renderer's Embree scene: on the example scenes, for a
// grid of camera rays, both find the same object and the same point (within float rounding).

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <string>

#include "cpu/embree_scene.h"
#include "illum/io/scene_files.h"
#include "illum/picker.h"

namespace illum {
namespace {

class PickerParity : public ::testing::TestWithParam<std::string> {};

TEST_P(PickerParity, SameHitsAsEmbree) {
  const Scene s = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + GetParam());
  const Picker picker(s);
  const cpu::EmbreeScene embree(s);
  const Camera& cam = s.camera;
  const int w = 64, h = 48;
  int hits = 0, agree = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Ray ray = cam.pixelRay(x, y, w, h);
      const float cosAxis = glm::dot(ray.direction, cam.forward());
      SurfaceHit e;
      const bool eh = embree.intersect(ray, cam.near / cosAxis, cam.far / cosAxis, e);
      const auto p = picker.pick(cam, ray);
      ASSERT_EQ(eh, p.has_value()) << "pixel " << x << "," << y;
      if (!eh) continue;
      ++hits;
      // A ray along a shared edge may meet either triangle of the same object; the point is
      // the same.
      const float scale = 1.0f + glm::length(e.position);
      EXPECT_EQ(e.object, p->object) << "pixel " << x << "," << y;
      EXPECT_LT(glm::length(e.position - p->position), 1e-4f * scale) << "pixel " << x << "," << y;
      const glm::vec3 en = glm::dot(e.normal, ray.direction) > 0.0f ? -e.normal : e.normal;
      if (glm::dot(en, p->normal) > 0.9999f) ++agree;
    }
  EXPECT_GT(hits, w * h / 20) << "the scene should fill part of the picture";
  // Normals agree except where a ray falls on an edge between triangles of different normals.
  EXPECT_GE(agree, hits * 99 / 100);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PickerParity,
                         ::testing::Values("sphere.json", "primitives.json", "two-lights.json",
                                           "mirrors.json", "textures.json"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.find('.'));
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace illum
