// A program on illum's portable core alone: parses a scene from text, checks a located error,
// and lights one point with the course model, against the value computed by hand, directly
// and through the tracer on the portable BVH.
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>

#include "illum/error.h"
#include "illum/model.h"
#include "illum/portable_render.h"
#include "illum/scene_file.h"

int main() {
  using namespace illum;
  // One white light at (0,0,10) straight above the point (0,0,0), normal +z, seen from (0,0,10).
  const Scene s = parseScene(R"({
    "camera": {"position": [0, 0, 10], "target": [0, 0, 0]},
    "lights": [{"position": [0, 0, 10], "diffuse": [1, 1, 1], "specular": [1, 1, 1]}],
    "objects": [{"shape": "sphere", "radius": 1,
                 "material": {"color": [1, 0.5, 0.25], "ambi": 0.2, "diff": 0.5, "spec": 0.4, "shine": 0.5}}]
  })",
                             "inline.json");
  const Material& m = s.objects.at(0).material;
  ShadingContext ctx;
  ctx.sceneAmbient = s.ambient;
  const glm::vec3 c =
      shadePoint(ctx, m, glm::vec3(0), glm::vec3(0, 0, 1), glm::vec3(0, 0, 10), s.lights);
  // model.md §2 with N = w = w_r = -u: ambi·col + diff·col·1 + spec·shine·1 (white light).
  const glm::vec3 expect = 0.2f * m.color + 0.5f * m.color + glm::vec3(0.4f * 0.5f);
  if (glm::length(c - expect) > 1e-5f) {
    std::printf("shade gave (%g %g %g), expected (%g %g %g)\n", c.x, c.y, c.z, expect.x, expect.y,
                expect.z);
    return 1;
  }
  // The same point through the CPU renderer's tracer on the portable BVH: the centre pixel of
  // a 9x7 picture sees (0,0,1); a corner sees the background.
  const Image traced = renderPortable(s, RenderOptions(9, 7));
  if (glm::length(traced.at(4, 3) - expect) > 1e-5f || glm::length(traced.at(0, 0)) != 0.0f) {
    std::printf("traced (%g %g %g), expected (%g %g %g)\n", traced.at(4, 3).x, traced.at(4, 3).y,
                traced.at(4, 3).z, expect.x, expect.y, expect.z);
    return 1;
  }
  try {
    parseScene("{\n  \"lights\": 3\n}", "bad.json");
    std::printf("no error for a bad scene\n");
    return 1;
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind("bad.json:2:", 0) != 0) {
      std::printf("unlocated error: %s\n", e.what());
      return 1;
    }
  }
  try {  // a mesh file needs illum::io: a located error, not a crash
    parseScene(R"({"objects": [{"shape": "mesh", "file": "bunny.obj"}]})", "mesh.json");
    std::printf("no error for a mesh file without io\n");
    return 1;
  } catch (const InputError& e) {
    std::printf("%s\n", e.what());
  }
  std::printf("core alone: ok\n");
  return 0;
}
