// Exact spheres (ellipsoids under a transform) as ray-cast impostors: the back faces of the
// proxy polyhedron around the unit sphere (sphereProxy), mapped by uWorldFromObject, cover
// the silhouette, even with the eye inside.
layout(location = 0) in vec3 aPosition;
uniform mat4 uClipFromWorld;
uniform mat4 uWorldFromObject;
out vec3 vPosition;

void main() {
  vec4 p = uWorldFromObject * vec4(aPosition, 1.0);
  vPosition = p.xyz;
  gl_Position = uClipFromWorld * p;
}
