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
#ifdef ILLUM_NO_DEPTH_CLAMP
  // Where OpenGL ES lacks GL_DEPTH_CLAMP (WebGL2), the proxy's vertices in front of the eye
  // are kept within the near and far planes, so that clipping does not cut the proxy where
  // the sphere itself is inside them: the pixels covered are the same (x, y and w are
  // unchanged), and the fragment shader writes the sphere's own depth and clips it.
  if (gl_Position.w > 0.0) gl_Position.z = clamp(gl_Position.z, -gl_Position.w, gl_Position.w);
#endif
}
