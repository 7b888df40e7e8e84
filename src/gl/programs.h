#pragma once
// The OpenGL renderer's lit programs: per model, a mesh program per pixel, one per vertex and
// the sphere impostor's, each with its uniform locations looked up once.

#include "illum/gl/gl_api.h"

#include "illum/model.h"

namespace illum::gl {

/// Uniform locations of a lit program, looked up once.
struct LitProgram {
  GLuint id = 0;
  bool sphere = false;  // the impostor program (culls front faces)
  GLint clipFromWorld, worldFromObject, normalFromObject, objectFromWorld, forward, nearPlane,
      farPlane;
  GLint eye, model, components, sceneAmbient, infiniteViewer, numLights, lightPos, lightAmbient,
      lightDiffuse, lightSpecular, color, ambi, diff, spec, shine;

  /// Looks the uniform locations up in program `id`.
  void locate();
};

/// A model's three lit programs. Meshes per pixel and per vertex are two programs
/// (ILLUM_PER_VERTEX), not one with a uniform branch, and each model has its own
/// (ILLUM_FIXED_MODEL): on a software rasteriser the branches not taken still cost time (a
/// fifth of the shine figure's frame for the model's).
struct ModelPrograms {
  LitProgram meshPixel, meshVertex, sphere;
};

/// Compiles and links m's three programs for `model`; throws GlError with the driver's log.
void buildModelPrograms(ModelPrograms& m, Model model);
/// Deletes m's programs (those built).
void releaseModelPrograms(const ModelPrograms& m);

}  // namespace illum::gl
