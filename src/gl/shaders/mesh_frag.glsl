in vec3 vPosition;
in vec3 vNormal;
in vec3 vColor;
uniform int uPerVertex;
out vec4 fragColor;

void main() {
  vec3 c;
  if (uPerVertex != 0) {
    c = vColor;
  } else {
    // Interpolated normal, renormalised: the CPU renderer does the same with barycentrics.
    c = shade(vPosition, faceViewer(normalize(vNormal), vPosition));
  }
  fragColor = vec4(illum_clamp_color(c), 1.0);
}
