// GLSL-side lighting state and the loop over the lights, around the shared formulas of
// include/illum/shading/illumination.glsl (which the shader assembly places just before).
// The C++ twin of shade() is illum::shadePoint (src/core/model.cpp): both loops call the same
// per-light functions, illum_light_direction and illum_light_contribution.

uniform vec3 uEye;              // camera position A
#ifdef ILLUM_FIXED_MODEL
const int uModel = ILLUM_FIXED_MODEL;  // the renderer builds one program per model
#else
uniform int uModel;             // ILLUM_MODEL_*
#endif
uniform int uComponents;        // ILLUM_AMBIENT | ILLUM_DIFFUSE | ILLUM_SPECULAR
uniform vec3 uSceneAmbient;     // the scene's ambient light
uniform vec3 uInfiniteViewer;   // camera's backward axis (opengl model's V)
uniform int uNumLights;        // at most ILLUM_MAX_LIGHTS (illumination.glsl)
uniform vec3 uLightPos[ILLUM_MAX_LIGHTS];
uniform vec3 uLightAmbient[ILLUM_MAX_LIGHTS];
uniform vec3 uLightDiffuse[ILLUM_MAX_LIGHTS];
uniform vec3 uLightSpecular[ILLUM_MAX_LIGHTS];

uniform vec3 uColor;            // material: Col^Ω and the coefficients
uniform float uAmbi;
uniform float uDiff;
uniform float uSpec;
uniform float uShine;

// Colour of point P with unit normal N facing the viewer (unclamped).
vec3 shade(vec3 P, vec3 N) {
  vec3 v = illum_view_vector(uModel, normalize(uEye - P), uInfiniteViewer);
  vec3 c = vec3(0.0);
  if ((uComponents & ILLUM_AMBIENT) != 0) c += illum_ambient(uModel, uColor, uAmbi, uSceneAmbient);
  for (int i = 0; i < uNumLights; ++i) {
    vec3 w;
    if (!illum_light_direction(P, uLightPos[i], w)) continue;
    c += illum_light_contribution(uModel, uComponents, N, w, v, uColor, uAmbi, uDiff, uSpec,
                                  uShine, uLightAmbient[i], uLightDiffuse[i], uLightSpecular[i]);
  }
  return c;
}

// N turned towards the viewer (model.md §7: surfaces are lit on the side facing the viewer).
vec3 faceViewer(vec3 N, vec3 P) {
  if (dot(N, uEye - P) < 0.0) return -N;
  return N;
}
