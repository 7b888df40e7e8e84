// Unlit overlays (lines, arrows, points, axes) in a flat colour: the source's "switch the
// light off, draw the lines, switch it back on".
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uClipFromWorld;
uniform float uPointSize;
out vec3 vColor;

void main() {
  vColor = aColor;
  gl_Position = uClipFromWorld * vec4(aPosition, 1.0);
  gl_PointSize = uPointSize;
}
