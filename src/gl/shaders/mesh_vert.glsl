// Meshes: world-space position and normal to the fragment stage (per-pixel shading), or, in
// the program built with ILLUM_PER_VERTEX, the colour evaluated here (Gouraud, as
// fixed-function OpenGL and libg3x do).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uClipFromWorld;
uniform mat4 uWorldFromObject;
uniform mat3 uNormalFromObject;   // inverse transpose of uWorldFromObject's 3x3 block

out vec3 vPosition;
out vec3 vNormal;
out vec3 vColor;

void main() {
  vec4 p = uWorldFromObject * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = normalize(uNormalFromObject * aNormal);
#ifdef ILLUM_PER_VERTEX
  vColor = illum_clamp_color(shade(vPosition, faceViewer(vNormal, vPosition)));
#else
  vColor = vec3(0.0);
#endif
  gl_Position = uClipFromWorld * p;
}
