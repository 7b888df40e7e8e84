in vec3 vPosition;
in vec3 vNormal;
in vec3 vColor;
out vec4 fragColor;

void main() {
#ifdef ILLUM_PER_VERTEX
  vec3 c = vColor;
#else
  // Interpolated normal, renormalised: the CPU renderer does the same with barycentrics.
  vec3 c = shade(vPosition, faceViewer(normalize(vNormal), vPosition));
#endif
  fragColor = ILLUM_OUTPUT(vec4(illum_clamp_color(c), 1.0));
}
