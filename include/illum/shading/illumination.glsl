// illumination.glsl -- THE single source of illum's illumination formulas.
//
// This file is valid GLSL 3.30 and valid C++ at once: C++ includes it through
// <illum/shading/shading.h> (which maps GLSL names to GLM), the OpenGL renderer embeds it
// verbatim in its shaders. Rules inside: no swizzles, `0.0f` style literals, no struct
// constructors, no texture sampling, no recursion, pow(0, s) guarded.
//
// Conventions (docs/model.md §1): every vector is a unit vector in one common frame.
//   N : surface normal at P, already turned towards the viewer
//   w : direction from P towards the light (P -> L)
//   v : direction from P towards the viewer, v = -u (u is the direction of observation)
//   col : the object's colour Col^Ω; La, Ld, Ls : the light's ambient/diffuse/specular colours
// Each function returns one term so that a caller can switch any of them off.
//
// The constants below are the only definition of the values C++ and GLSL share: illum::Model
// and illum::Component (illum/model.h) take their values from them, and the OpenGL renderer
// sizes its light arrays (C++ and shader) with ILLUM_MAX_LIGHTS.

// An output parameter: `out T` in GLSL; C++ (shading.h) defines it as a reference T&.
#ifndef ILLUM_OUT
#define ILLUM_OUT(T) out T
#endif

// The models, as in the scene-file key "model".
const int ILLUM_MODEL_COURSE = 0;       // the course's model (model.md §2), the default
const int ILLUM_MODEL_OPENGL = 1;       // fixed-function OpenGL as libg3x sets it (model.md §3)
const int ILLUM_MODEL_PHONG = 2;        // textbook Phong: (v.w_r)^(128 shine), local viewer
const int ILLUM_MODEL_BLINN_PHONG = 3;  // textbook Blinn-Phong: (N.H)^(128 shine), local viewer
const int ILLUM_MODEL_COUNT = 4;        // how many models there are (arrays indexed by model)

// Component mask bits (the --components option).
const int ILLUM_AMBIENT = 1;
const int ILLUM_DIFFUSE = 2;
const int ILLUM_SPECULAR = 4;
const int ILLUM_ALL_COMPONENTS = 7;

// OpenGL's default global ambient light GL_LIGHT_MODEL_AMBIENT = (0.2, 0.2, 0.2, 1),
// never changed by libg3x (model.md §3).
const float ILLUM_GL_GLOBAL_AMBIENT = 0.2f;

// The most lights the OpenGL renderer draws: the size of its shaders' light arrays
// (src/gl/shaders/lighting.glsl) and of the C++ side that fills them (model.md §3).
const int ILLUM_MAX_LIGHTS = 16;

// x^e for x >= 0 without pow(0, e), which GLSL leaves undefined; 0^0 is taken as 1
// (as OpenGL's fixed-function lighting does for shininess 0).
ILLUM_FN float illum_pow(float x, float e) {
  if (x <= 0.0f) {
    if (e <= 0.0f) return 1.0f;
    return 0.0f;
  }
  return pow(x, e);
}

// The course's highlight exponent 1/(1-shine) (model.md §2): 0.2 -> 1.25, 0.5 -> 2, 0.8 -> 5,
// 0.99 -> 100. Only meaningful for shine < 1; see illum_course_highlight for shine = 1.
ILLUM_FN float illum_course_exponent(float shine) {
  return 1.0f / (1.0f - shine);
}

// The course's highlight falloff (v.w_r)^(1/(1-shine)) for c = v.w_r = -u.w_r (model.md §2).
// Zero where c <= 0. Limit shine -> 1 (documented choice): x^inf is 1 at x = 1 and 0 below,
// so for shine >= 1 the highlight is a single direction of weight 1 (exactly along w_r) and
// vanishes everywhere else; finite, never NaN or infinity.
ILLUM_FN float illum_course_highlight(float c, float shine) {
  if (c <= 0.0f) return 0.0f;
  if (shine >= 1.0f) {
    if (c >= 1.0f) return 1.0f;
    return 0.0f;
  }
  return illum_pow(c, illum_course_exponent(shine));
}

// OpenGL's shininess exponent as g3x_Material sets it: GL_SHININESS = 128 * shine (model.md §3).
ILLUM_FN float illum_gl_shininess(float shine) {
  return 128.0f * shine;
}

// Mirror direction of w about N: w_r = 2 (N.w) N - w (the source's construction; equals
// GLSL's reflect(-w, N)).
ILLUM_FN vec3 illum_mirror(vec3 N, vec3 w) {
  return 2.0f * dot(N, w) * N - w;
}

// The unit direction w from P towards a light at Lpos (model.md §1), written to w; false (w
// left unset) when the light is exactly at P, where it lights nothing.
ILLUM_FN bool illum_light_direction(vec3 P, vec3 Lpos, ILLUM_OUT(vec3) w) {
  vec3 toLight = Lpos - P;
  float d = length(toLight);
  if (d <= 0.0f) return false;
  w = toLight / d;
  return true;
}

// Ambient term, counted once per point (not per light).
//   course, phong, blinn-phong: ambi * Col^Ω * sceneAmbient (model.md §2 ①, §7: white by default)
//   opengl: the global part only, 0.2 * ambi * col; each light adds La * ambi * col in
//   illum_light_ambient (model.md §3).
ILLUM_FN vec3 illum_ambient(int model, vec3 col, float ambi, vec3 sceneAmbient) {
  if (model == ILLUM_MODEL_OPENGL) return ILLUM_GL_GLOBAL_AMBIENT * ambi * col;
  return ambi * col * sceneAmbient;
}

// The per-light ambient of the OpenGL variant: La * ambi * col (zero in the other models,
// where a light's ambient colour is not used, model.md §7).
ILLUM_FN vec3 illum_light_ambient(int model, vec3 col, float ambi, vec3 La) {
  if (model == ILLUM_MODEL_OPENGL) return La * ambi * col;
  return vec3(0.0f);
}

// Diffuse (Lambert) term for one light: diff * (N.w) * Col^Ω * Ld, zero where N.w <= 0
// (light below the horizon). The same in every model (model.md §2 ②, §3).
ILLUM_FN vec3 illum_diffuse(vec3 N, vec3 w, vec3 col, float diff, vec3 Ld) {
  float nw = dot(N, w);
  if (nw <= 0.0f) return vec3(0.0f);
  return diff * nw * col * Ld;
}

// Specular term for one light; zero where N.w <= 0 in every model.
//   course     : spec * shine * (v.w_r)^(1/(1-shine)) * Ls          (model.md §2 ③, untinted)
//   opengl     : spec * col * (N.H)^(128 shine) * Ls, H = normalize(w + v), v = (0,0,1) in
//                eye space, i.e. the infinite viewer the caller passes in  (model.md §3, tinted)
//   phong      : spec * (v.w_r)^(128 shine) * Ls                      (untinted)
//   blinn-phong: spec * (N.H)^(128 shine) * Ls                        (untinted)
ILLUM_FN vec3 illum_specular(int model, vec3 N, vec3 w, vec3 v, vec3 col, float spec,
                             float shine, vec3 Ls) {
  float nw = dot(N, w);
  if (nw <= 0.0f) return vec3(0.0f);
  if (model == ILLUM_MODEL_COURSE) {
    float c = dot(v, illum_mirror(N, w));
    return spec * shine * illum_course_highlight(c, shine) * Ls;
  }
  if (model == ILLUM_MODEL_PHONG) {
    float c = max(dot(v, illum_mirror(N, w)), 0.0f);
    return spec * illum_pow(c, illum_gl_shininess(shine)) * Ls;
  }
  vec3 H = normalize(w + v);
  float nh = max(dot(N, H), 0.0f);
  float f = illum_pow(nh, illum_gl_shininess(shine));
  if (model == ILLUM_MODEL_OPENGL) return f * spec * col * Ls;
  return f * spec * Ls;
}

// The full contribution of one point light (its per-light ambient, diffuse and specular
// terms), each kept only if its bit is set in `components`. With one bit (ILLUM_AMBIENT,
// ILLUM_DIFFUSE or ILLUM_SPECULAR) it is that term alone, as illum::lightTerms takes it.
ILLUM_FN vec3 illum_light_contribution(int model, int components, vec3 N, vec3 w, vec3 v,
                                       vec3 col, float ambi, float diff, float spec,
                                       float shine, vec3 La, vec3 Ld, vec3 Ls) {
  vec3 c = vec3(0.0f);
  if ((components & ILLUM_AMBIENT) != 0) c += illum_light_ambient(model, col, ambi, La);
  if ((components & ILLUM_DIFFUSE) != 0) c += illum_diffuse(N, w, col, diff, Ld);
  if ((components & ILLUM_SPECULAR) != 0)
    c += illum_specular(model, N, w, v, col, spec, shine, Ls);
  return c;
}

// The view vector a model uses: the per-point direction to the eye (local viewer), or for
// the OpenGL variant the infinite viewer, (0,0,1) in eye space = the camera's backward axis.
ILLUM_FN vec3 illum_view_vector(int model, vec3 toEyeLocal, vec3 toEyeInfinite) {
  if (model == ILLUM_MODEL_OPENGL) return toEyeInfinite;
  return toEyeLocal;
}

// Final colour: clamped to [0,1] per channel (model.md §2); no gamma.
ILLUM_FN vec3 illum_clamp_color(vec3 c) {
  return clamp(c, vec3(0.0f), vec3(1.0f));
}
