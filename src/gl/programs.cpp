// The lit programs (programs.h): the embedded stages assembled around illumination.glsl with
// the model fixed, and their uniform locations.

#include "gl/programs.h"

#include <string>

#include "gl/embedded_glsl.h"
#include "illum/gl/shader.h"

namespace illum::gl {

void LitProgram::locate() {
  auto u = [this](const char* n) { return glGetUniformLocation(id, n); };
  clipFromWorld = u("uClipFromWorld");
  worldFromObject = u("uWorldFromObject");
  normalFromObject = u("uNormalFromObject");
  objectFromWorld = u("uObjectFromWorld");
  forward = u("uForward");
  nearPlane = u("uNear");
  farPlane = u("uFar");
  eye = u("uEye");
  model = u("uModel");
  components = u("uComponents");
  sceneAmbient = u("uSceneAmbient");
  infiniteViewer = u("uInfiniteViewer");
  numLights = u("uNumLights");
  lightPos = u("uLightPos");
  lightAmbient = u("uLightAmbient");
  lightDiffuse = u("uLightDiffuse");
  lightSpecular = u("uLightSpecular");
  color = u("uColor");
  ambi = u("uAmbi");
  diff = u("uDiff");
  spec = u("uSpec");
  shine = u("uShine");
}

void buildModelPrograms(ModelPrograms& m, Model model) {
  const std::string fixed =
      "#define ILLUM_FIXED_MODEL " + std::to_string(static_cast<int>(model)) + "\n";
  const std::string perVertex = fixed + "#define ILLUM_PER_VERTEX 1\n";
  const std::string name = std::string(" (") + modelName(model) + ")";
  m.meshPixel.id =
      buildProgram("mesh" + name, assembleStage(embedded::mesh_vert, true, fixed.c_str()),
                   assembleStage(embedded::mesh_frag, true, fixed.c_str()));
  m.meshPixel.locate();
  m.meshVertex.id = buildProgram("mesh per vertex" + name,
                                 assembleStage(embedded::mesh_vert, true, perVertex.c_str()),
                                 assembleStage(embedded::mesh_frag, true, perVertex.c_str()));
  m.meshVertex.locate();
  m.sphere.id =
      buildProgram("sphere" + name, assembleStage(embedded::sphere_vert, true, fixed.c_str()),
                   assembleStage(embedded::sphere_frag, true, fixed.c_str()));
  m.sphere.locate();
  m.sphere.sphere = true;
}

void releaseModelPrograms(const ModelPrograms& m) {
  for (GLuint id : {m.meshPixel.id, m.meshVertex.id, m.sphere.id})
    if (id) glDeleteProgram(id);
}

}  // namespace illum::gl
