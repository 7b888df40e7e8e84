#pragma once
// freeglut 3.4's shapes as data, without OpenGL: the vertices, normals and draw calls that its
// glutSolid*/glutWire* functions issue (fg_geometry.c's layout, arithmetic in float as there),
// so that our libg3x draws the very triangles freeglut draws. glut_shapes.cpp draws them.

#include <cstdint>
#include <vector>

namespace illum::g3x::glut {

/// The primitive of a draw call (GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_LINES, GL_LINE_STRIP,
/// GL_LINE_LOOP).
enum class Mode { Triangles, TriangleStrip, Lines, LineStrip, LineLoop };

/// `parts` draw calls of `perPart` vertices each: glDrawElements on consecutive runs of
/// `indices` (16-bit, as freeglut's), or glDrawArrays(first = i·perPart) when it is empty.
struct Batch {
  Mode mode = Mode::Triangles;
  int parts = 0, perPart = 0;
  std::vector<std::uint16_t> indices;
};

/// A shape: per-vertex positions and normals (x, y, z each), texture coordinates (s, t; none
/// for most shapes), and its draw calls in order.
struct Shape {
  std::vector<float> vertices, normals, texcoords;
  std::vector<Batch> batches;
  int vertexCount() const { return static_cast<int>(vertices.size() / 3); }
};

/// glutSolidSphere / glutWireSphere (wire = true): `slices` about z, `stacks` from +z to −z.
/// Empty for slices < 1 or stacks < 2.
Shape sphere(float radius, int slices, int stacks, bool wire);
/// glutSolidCone / glutWireCone: base disc at z = 0, apex at z = height. Empty for slices < 1
/// or stacks < 1.
Shape cone(float base, float height, int slices, int stacks, bool wire);
/// glutSolidCylinder / glutWireCylinder: from z = 0 to z = height, both ends capped.
Shape cylinder(float radius, float height, int slices, int stacks, bool wire);
/// glutSolidTorus / glutWireTorus: about z, tube radius `inner`, centre-line radius `outer`.
/// Empty for sides < 2 or rings < 2.
Shape torus(float inner, float outer, int sides, int rings, bool wire);

/// freeglut's polyhedra, flat-shaded (one normal per face).
enum class Solid { Cube, Tetrahedron, Octahedron, Dodecahedron, Icosahedron, RhombicDodecahedron };
/// The polyhedron; `size` scales the cube only (glutSolidCube's edge), the others have their
/// fixed size (circumradius 1, except the dodecahedron: √3).
Shape polyhedron(Solid solid, float size, bool wire);
/// glutSolidSierpinskiSponge: 4^levels tetrahedra (none for levels < 0).
Shape sierpinskiSponge(int levels, const double offset[3], float scale, bool wire);

/// Draws a shape as freeglut's OpenGL 1.1 path does: client-side vertex, normal (and texture
/// coordinate) arrays, enabled for its draw calls and disabled after them.
void draw(const Shape& shape);

}  // namespace illum::g3x::glut
