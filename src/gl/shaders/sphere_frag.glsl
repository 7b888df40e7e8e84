in vec3 vPosition;
uniform mat4 uClipFromWorld;
uniform mat4 uObjectFromWorld;
uniform mat3 uNormalFromObject;
uniform vec3 uForward;   // the camera's unit view axis
uniform float uNear;
uniform float uFar;
out vec4 fragColor;

void main() {
  // The ray of this pixel centre, in object space where the sphere is the unit sphere.
  vec3 d = normalize(vPosition - uEye);
  vec3 o = (uObjectFromWorld * vec4(uEye, 1.0)).xyz;
  vec3 od = mat3(uObjectFromWorld) * d;
  float a = dot(od, od);
  float b = dot(o, od);
  vec3 perp = o - (b / a) * od;
  float disc = a * (1.0 - dot(perp, perp));
  if (disc < 0.0) discard;
  float s = sqrt(disc);
  float q = -(b + (b >= 0.0 ? s : -s));
  float t0 = q / a;
  float t1 = (q != 0.0) ? (dot(o, o) - 1.0) / q : t0;
  float tn = min(t0, t1), tf = max(t0, t1);
  // Near and far clip by depth along the view axis, as the CPU renderer and OpenGL do.
  float axis = dot(d, uForward);
  float t = tn;
  if (t * axis < uNear) t = tf;
  if (t * axis < uNear || t * axis > uFar) discard;
  vec3 P = uEye + t * d;
  vec3 N = normalize(uNormalFromObject * (o + t * od));
  vec4 clip = uClipFromWorld * vec4(P, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
  fragColor = ILLUM_OUTPUT(vec4(illum_clamp_color(shade(P, faceViewer(N, P))), 1.0));
}
