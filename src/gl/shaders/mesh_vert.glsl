// Meshes: world-space position and normal to the fragment stage (per-pixel shading), or the
// colour evaluated here (per-vertex, Gouraud, as fixed-function OpenGL and libg3x do).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uClipFromWorld;
uniform mat4 uWorldFromObject;
uniform mat3 uNormalFromObject;   // inverse transpose of uWorldFromObject's 3x3 block
uniform int uPerVertex;

out vec3 vPosition;
out vec3 vNormal;
out vec3 vColor;

void main() {
  vec4 p = uWorldFromObject * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  vNormal = normalize(uNormalFromObject * aNormal);
  vColor = vec3(0.0);
  if (uPerVertex != 0) vColor = illum_clamp_color(shade(vPosition, faceViewer(vNormal, vPosition)));
  gl_Position = uClipFromWorld * p;
}
