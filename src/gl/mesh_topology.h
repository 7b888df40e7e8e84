#pragma once
// Whether a triangle mesh bounds a solid: what makes back-face culling exact.

#include "illum/mesh.h"

namespace illum {

/// True when `mesh` is closed and wound outward, so that from any viewpoint outside it
/// only its counter-clockwise (front) faces can be seen first:
/// - every edge is shared by exactly two triangles that run along it in opposite
///   directions, either through the same two vertex indices or across a seam of
///   coincident vertices (the duplicated rows of a generated torus or sphere, the poles,
///   the edges of a cube's faces), after dropping triangles with two coincident corners;
/// - every connected part encloses a positive volume (counter-clockwise seen from outside).
/// Coincident means within 1e-5 of the mesh's size. An empty mesh is not a solid.
bool boundsSolid(const Mesh& mesh);

}  // namespace illum
