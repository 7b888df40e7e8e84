#pragma once
// Generated primitives, tessellated with a resolution parameter (the number of segments
// around the main axis). All are centred on the origin, Z up; place them with a transform.

#include "illum/mesh.h"

namespace illum {

/// Sphere of the given radius: `resolution` segments around z, resolution/2 rings.
Mesh makeSphere(float radius, int resolution);
/// Axis-aligned cube of edge `size` (as glutSolidCube), 4 vertices per face (flat normals),
/// each face split into resolution × resolution quads.
Mesh makeCube(float size, int resolution);
/// Closed cylinder of radius r along z from -height/2 to +height/2, with caps.
Mesh makeCylinder(float radius, float height, int resolution);
/// Closed cone: base disc of radius r at z = 0, apex at z = height (as glutSolidCone).
Mesh makeCone(float radius, float height, int resolution);
/// Torus about the z axis: `major` radius of the centre circle, `minor` of the tube.
Mesh makeTorus(float major, float minor, int resolution);
/// Square in the z = 0 plane of edge `size`, normal +z, resolution × resolution quads.
Mesh makePlane(float size, int resolution);

}  // namespace illum
